# augur-replay: a recording (the plant's CSV, or any CSV with --map) published as DDS
# Telemetry through the feed augur-plant publish uses (augur::telemetry_writer). The
# recording's reader is base's (augur/recording.h): the replay does not link the plant.
add_executable(augur-replay augur_replay.cpp)
target_link_libraries(augur-replay PRIVATE augur::base augur::telemetry_writer)
