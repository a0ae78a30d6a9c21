add_executable(augur_reasoning_tests
  source_model_test.cpp
  recoding_test.cpp
  mask_test.cpp
  behaviour_table_test.cpp
  quality_test.cpp
  mask_search_test.cpp
  forecaster_test.cpp
  alarm_filter_test.cpp
  model_checks_test.cpp
  generative_model_test.cpp
  shaken_flight_test.cpp)
# Only the tests link the plant: the engine itself knows nothing of aircraft.
target_link_libraries(augur_reasoning_tests PRIVATE augur::reasoning augur::plant GTest::gtest_main)
# The prefix lets `ctest -R reasoning` select the engine's tests.
gtest_discover_tests(augur_reasoning_tests TEST_PREFIX "reasoning." DISCOVERY_TIMEOUT 60)
