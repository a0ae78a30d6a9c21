# The DDS wire over Cyclone in one process, on the loopback-only configuration. The
# prefix lets `ctest -R dds` select these tests.
add_executable(augur_dds_tests wire_test.cpp)
target_compile_definitions(augur_dds_tests PRIVATE
  AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml")
target_link_libraries(augur_dds_tests PRIVATE augur::wire GTest::gtest_main)
gtest_discover_tests(augur_dds_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 10)
