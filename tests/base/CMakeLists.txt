# The common vocabulary (idl/include/augur/, base/ after the re-layout): what every tool
# prints with. The prefix lets `ctest -R base` select these tests.
add_executable(augur_base_tests printable_test.cpp json_test.cpp number_text_test.cpp status_test.cpp wire_names_test.cpp)
target_link_libraries(augur_base_tests PRIVATE augur::base GTest::gtest_main)
gtest_discover_tests(augur_base_tests TEST_PREFIX "base." DISCOVERY_TIMEOUT 60)
