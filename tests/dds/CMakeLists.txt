# The DDS wire over Cyclone on the loopback-only configuration: in one process
# (wire_test.cpp), and between this process and the real `augur-plant publish`
# (publisher_test.cpp); the channel list against the generated Telemetry type
# (telemetry_channels_test.cpp). The prefix lets `ctest -R dds` select these tests.
add_executable(augur_dds_tests wire_test.cpp publisher_test.cpp telemetry_channels_test.cpp)
target_include_directories(augur_dds_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_dds_tests PRIVATE
  AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>")
target_link_libraries(augur_dds_tests PRIVATE augur::wire augur::plant GTest::gtest_main)
add_dependencies(augur_dds_tests augur-plant)
gtest_discover_tests(augur_dds_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 10)

# augur-service as a separate process, fed by augur-plant publish or by this process.
add_executable(augur_service_dds_tests service_test.cpp service_watchdog_test.cpp hostile_input_test.cpp)
target_link_libraries(augur_service_dds_tests PRIVATE augur::wire GTest::gtest_main)
augur_test_uses_processes(augur_service_dds_tests)
gtest_discover_tests(augur_service_dds_tests TEST_PREFIX "dds.service." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 90)
