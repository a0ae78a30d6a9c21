add_executable(augur_service_tests
  grid_resampler_test.cpp
  nominal_watch_test.cpp
  likelihood_watch_test.cpp
  consultation_test.cpp
  excitation_test.cpp
  aircraft_monitor_test.cpp
  evaluation_test.cpp
  eval_tool_test.cpp)
target_include_directories(augur_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_service_tests PRIVATE AUGUR_EVAL_BIN="$<TARGET_FILE:augur-eval>")
add_dependencies(augur_service_tests augur-eval)
target_link_libraries(augur_service_tests PRIVATE augur::evaluation GTest::gtest_main)
gtest_discover_tests(augur_service_tests DISCOVERY_TIMEOUT 60)

# The report writer alone (no flights); the prefix lets `ctest -R report` select it.
add_executable(augur_report_tests report_test.cpp)
target_include_directories(augur_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(augur_report_tests PRIVATE augur::evaluation GTest::gtest_main)
gtest_discover_tests(augur_report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 60)
