# The whole system end to end: publisher -> augur-service -> augur-console, as processes.
add_executable(augur_e2e_tests end_to_end_test.cpp)
target_include_directories(augur_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
target_link_libraries(augur_e2e_tests PRIVATE augur::wire GTest::gtest_main)
augur_test_uses_processes(augur_e2e_tests)
gtest_discover_tests(augur_e2e_tests TEST_PREFIX "e2e." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)
