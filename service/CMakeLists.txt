find_package(Threads REQUIRED)

# The core: the per-aircraft monitor, a pure state machine over timestamped samples,
# and the fleet of monitors with its admission rules. No DDS and no clock: time comes
# with the samples, and the fleet is handed the monotonic time a sample arrived.
add_library(augur_monitor
  src/telemetry.cpp
  src/grid_resampler.cpp
  src/model_reader.cpp
  src/nominal_watch.cpp
  src/transition_model.cpp
  src/likelihood_watch.cpp
  src/detector.cpp
  src/consultation.cpp
  src/data_model.cpp
  src/augur_score.cpp
  src/excitation.cpp
  src/sensor_noise.cpp
  src/watch_rows.cpp
  src/aircraft_monitor.cpp
  src/monitor_settings.cpp
  src/setting.cpp
  src/admission.cpp
  src/fleet.cpp)
add_library(augur::monitor ALIAS augur_monitor)
target_include_directories(augur_monitor PUBLIC include PRIVATE src)
target_link_libraries(augur_monitor PUBLIC augur::base augur::reasoning augur::library_model)

# augur-service: the DDS edge around the core (service/node): configuration, the wire
# messages, the ingest (reader and takes), the outbox (writers), the node wiring them,
# the supervisor. DDS stays in this folder.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(augur_node node/service_config.cpp node/wire_messages.cpp node/service_log.cpp
  node/ingest.cpp node/outbox.cpp node/ingest_watch.cpp node/service_node.cpp)
add_library(augur::node ALIAS augur_node)
target_include_directories(augur_node PUBLIC node)
target_link_libraries(augur_node PUBLIC augur::monitor augur::library augur::wire augur::service_config_proto)
target_sources(augur_node PRIVATE node/service_settings.cpp)  # the settings' table
add_executable(augur-service node/main.cpp node/supervisor.cpp)
target_link_libraries(augur-service PRIVATE augur::node PkgConfig::SYSTEMD Threads::Threads)
install(TARGETS augur-service RUNTIME DESTINATION bin)
