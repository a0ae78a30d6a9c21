add_executable(augur_plant_tests
  parameters_test.cpp
  flight_test.cpp
  linearization_test.cpp
  recording_test.cpp
  sensors_test.cpp
  tool_test.cpp)
target_include_directories(augur_plant_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(augur_plant_tests PRIVATE augur::plant GTest::gtest_main)
target_compile_definitions(augur_plant_tests PRIVATE
  AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>")
add_dependencies(augur_plant_tests augur-plant)
gtest_discover_tests(augur_plant_tests DISCOVERY_TIMEOUT 60)
