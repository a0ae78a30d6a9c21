find_package(Threads REQUIRED)

# The monitor: a pure state machine per aircraft over timestamped samples (no DDS, no
# clock), and, as it arrives, the DDS node around it.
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
  src/aircraft_monitor.cpp)
add_library(augur::monitor ALIAS augur_monitor)
target_include_directories(augur_monitor PUBLIC include PRIVATE src)
target_link_libraries(augur_monitor PUBLIC augur::status augur::reasoning augur::library)

# augur-eval: the monitor over seeded plant flights (the only part of service/ that
# flies the plant).
add_library(augur_evaluation eval/evaluation.cpp eval/report.cpp eval/svg.cpp)
add_library(augur::evaluation ALIAS augur_evaluation)
target_include_directories(augur_evaluation PUBLIC eval)
target_link_libraries(augur_evaluation PUBLIC augur::monitor augur::library_learning augur::plant Threads::Threads)
add_executable(augur-eval eval/main.cpp eval/commands.cpp eval/recognize_command.cpp)
target_link_libraries(augur-eval PRIVATE augur::evaluation)
