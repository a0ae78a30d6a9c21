# The publishers of clients/ as separate processes on the loopback-only configuration:
# augur-replay read by this process (replay_test.cpp), the plain-C example watched
# through the real augur-service (c_publisher_test.cpp). The prefix lets
# `ctest -R clients` select these tests.
add_executable(augur_clients_publishers_tests replay_test.cpp c_publisher_test.cpp)
target_include_directories(augur_clients_publishers_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
target_link_libraries(augur_clients_publishers_tests PRIVATE augur::wire augur::plant GTest::gtest_main)
augur_test_uses_processes(augur_clients_publishers_tests)
gtest_discover_tests(augur_clients_publishers_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 60)
