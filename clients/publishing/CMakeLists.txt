# The Telemetry feed every Augur publisher shares (augur-plant publish, augur-replay):
# the writer with its flow control, the pacing, the signals, the shared flags and the
# check of sample times. It needs the wire (augur::wire) and base alone.
add_library(augur_telemetry_writer STATIC telemetry_writer.cpp telemetry_feed.cpp)
add_library(augur::telemetry_writer ALIAS augur_telemetry_writer)
target_include_directories(augur_telemetry_writer PUBLIC include)
target_link_libraries(augur_telemetry_writer PUBLIC augur::base augur::wire)
