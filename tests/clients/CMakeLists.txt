# augur-console (clients/console): its model, views and formats on known samples
# (DDS-free, an in-memory screen), and the real console as a process beside the real
# service and plant publisher. The prefix lets `ctest -R clients` select them.
add_executable(augur_console_tests
  console_render_test.cpp
  console_fleet_view_test.cpp
  console_formats_test.cpp)
target_link_libraries(augur_console_tests PRIVATE augur::console_wire GTest::gtest_main)
gtest_discover_tests(augur_console_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 20)

add_executable(augur_console_dds_tests console_dds_test.cpp)
target_include_directories(augur_console_dds_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_console_dds_tests PRIVATE
  AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  AUGUR_CONSOLE_BIN="$<TARGET_FILE:augur-console>"
  AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>"
  AUGUR_SERVICE_BIN="$<TARGET_FILE:augur-service>"
  AUGUR_LIBRARY_BIN="$<TARGET_FILE:augur-library>")
target_link_libraries(augur_console_dds_tests PRIVATE GTest::gtest_main)
add_dependencies(augur_console_dds_tests augur-console augur-plant augur-service augur-library)
gtest_discover_tests(augur_console_dds_tests TEST_PREFIX "clients." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 30)
