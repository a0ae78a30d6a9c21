add_executable(augur_service_tests
  grid_resampler_test.cpp
  nominal_watch_test.cpp
  consultation_test.cpp
  aircraft_monitor_test.cpp)
target_link_libraries(augur_service_tests PRIVATE augur::monitor augur::library_learning GTest::gtest_main)
gtest_discover_tests(augur_service_tests DISCOVERY_TIMEOUT 60)
