# The deployment files in deploy/: the systemd unit's hardening, as systemd-analyze
# scores it. The prefix lets `ctest -R deploy` select these tests.
add_executable(augur_deploy_tests unit_security_test.cpp)
target_include_directories(augur_deploy_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_deploy_tests PRIVATE
  AUGUR_SERVICE_UNIT="${PROJECT_SOURCE_DIR}/deploy/augur-service.service")
target_link_libraries(augur_deploy_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(augur_deploy_tests TEST_PREFIX "deploy." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 30)
