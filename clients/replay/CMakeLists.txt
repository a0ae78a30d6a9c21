# augur-replay: a recording (the plant's CSV, or any CSV with --map) published as DDS
# Telemetry through the feed augur-plant publish uses (augur::telemetry_writer). From
# the plant it takes only the DDS-free CSV reader (augur/plant/recording.h).
add_executable(augur-replay augur_replay.cpp)
target_link_libraries(augur-replay PRIVATE augur::plant augur::telemetry_writer)
