# The publishers of clients/ as separate processes on the loopback-only configuration:
# augur-replay read by this process (replay_test.cpp), the plain-C example watched
# through the real augur-service (c_publisher_test.cpp). The prefix lets
# `ctest -R clients` select these tests.
add_executable(augur_clients_publishers_tests replay_test.cpp c_publisher_test.cpp)
target_include_directories(augur_clients_publishers_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/dds)
target_compile_definitions(augur_clients_publishers_tests PRIVATE
  AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>"
  AUGUR_REPLAY_BIN="$<TARGET_FILE:augur-replay>"
  AUGUR_C_PUBLISHER_BIN="$<TARGET_FILE:augur-c-publisher>"
  AUGUR_SERVICE_BIN="$<TARGET_FILE:augur-service>"
  AUGUR_LIBRARY_BIN="$<TARGET_FILE:augur-library>")
target_link_libraries(augur_clients_publishers_tests PRIVATE augur::wire augur::plant GTest::gtest_main)
add_dependencies(augur_clients_publishers_tests
  augur-plant augur-replay augur-c-publisher augur-service augur-library)
gtest_discover_tests(augur_clients_publishers_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 60)
