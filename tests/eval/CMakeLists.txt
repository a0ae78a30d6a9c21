# augur-eval: the evaluation over seeded flights and the tool as a process.
add_executable(augur_eval_tests evaluation_test.cpp campaign_test.cpp eval_tool_test.cpp)
target_include_directories(augur_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/service ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_eval_tests PRIVATE AUGUR_EVAL_BIN="$<TARGET_FILE:augur-eval>")
add_dependencies(augur_eval_tests augur-eval)
target_link_libraries(augur_eval_tests PRIVATE augur::evaluation GTest::gtest_main)
gtest_discover_tests(augur_eval_tests DISCOVERY_TIMEOUT 60)

# The report writer alone (no flights); the prefix lets `ctest -R report` select it.
add_executable(augur_report_tests report_test.cpp)
target_include_directories(augur_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(augur_report_tests PRIVATE augur::evaluation GTest::gtest_main)
gtest_discover_tests(augur_report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 60)
