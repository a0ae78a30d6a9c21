add_executable(augur_plant_tests
  parameters_test.cpp)
target_link_libraries(augur_plant_tests PRIVATE augur::plant GTest::gtest_main)
gtest_discover_tests(augur_plant_tests DISCOVERY_TIMEOUT 60)
