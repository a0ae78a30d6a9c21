# The monitor: a pure state machine per aircraft over timestamped samples (no DDS, no
# clock), and, as it arrives, the DDS node around it.
add_library(augur_monitor
  src/telemetry.cpp
  src/grid_resampler.cpp
  src/model_reader.cpp
  src/nominal_watch.cpp
  src/consultation.cpp
  src/aircraft_monitor.cpp)
add_library(augur::monitor ALIAS augur_monitor)
target_include_directories(augur_monitor PUBLIC include PRIVATE src)
target_link_libraries(augur_monitor PUBLIC augur::status augur::reasoning augur::library)
