# augur-console (clients/console): its model, views and formats on known samples
# (DDS-free, an in-memory screen), and the real console as a process beside the real
# service and plant publisher. The prefix lets `ctest -R clients` select them.
add_executable(augur_console_tests
  console_render_test.cpp
  console_fleet_view_test.cpp
  console_formats_test.cpp)
target_link_libraries(augur_console_tests PRIVATE augur::console_view augur::client_wire GTest::gtest_main)
gtest_discover_tests(augur_console_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 20)

add_executable(augur_console_dds_tests console_dds_test.cpp)
target_link_libraries(augur_console_dds_tests PRIVATE augur::wire augur::base GTest::gtest_main)
augur_test_uses_processes(augur_console_dds_tests)
gtest_discover_tests(augur_console_dds_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 30)
