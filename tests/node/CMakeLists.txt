# The DDS-free core of the service node (service/node/): the configuration layers,
# the fleet of monitors, the wire messages and the log line, without a DDS
# participant. The plant and the learned thesis library come from the monitor's test
# helpers (tests/service/plant_flights.h, tests/library/thesis_models.h). The prefix
# lets `ctest -R node` select these tests.
add_executable(augur_node_tests config_test.cpp fleet_test.cpp ingest_watch_test.cpp wire_messages_test.cpp log_line_test.cpp)
target_include_directories(augur_node_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/service
  ${PROJECT_SOURCE_DIR}/tests/library
  ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_node_tests PRIVATE
  AUGUR_EXAMPLE_CONFIG="${PROJECT_SOURCE_DIR}/deploy/augur-service.conf")
target_link_libraries(augur_node_tests PRIVATE
  augur::node augur::library_learning augur::plant GTest::gtest_main)
gtest_discover_tests(augur_node_tests TEST_PREFIX "node." DISCOVERY_TIMEOUT 60)
