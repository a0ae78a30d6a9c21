# The service's core: the resampler, the watches, the consultation and the monitor's
# state machine, over the plant's flights and the thesis's library learned from it
# (plant_flights.h).
add_executable(augur_service_tests
  grid_resampler_test.cpp
  nominal_watch_test.cpp
  likelihood_watch_test.cpp
  consultation_test.cpp
  excitation_test.cpp
  model_reader_test.cpp
  sensor_noise_test.cpp
  aircraft_monitor_test.cpp
  monitor_settings_test.cpp)
target_include_directories(augur_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(augur_service_tests PRIVATE augur::monitor augur::library_learning augur::plant GTest::gtest_main)
gtest_discover_tests(augur_service_tests DISCOVERY_TIMEOUT 60)
