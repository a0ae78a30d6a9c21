# Fuzz targets as seeded mutation loops in GoogleTest (tests/support/seeded_fuzz.h):
# deterministic, a bounded number of inputs and a few seconds of wall time each, over
# the committed corpora in corpus/. The prefix lets `ctest -R fuzz` select them.
add_executable(augur_fuzz_tests library_import_fuzz_test.cpp)
target_include_directories(augur_fuzz_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_fuzz_tests PRIVATE AUGUR_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(augur_fuzz_tests PRIVATE augur::library GTest::gtest_main)
gtest_discover_tests(augur_fuzz_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# The telemetry path into the fleet of monitors, with the plant's flights and the
# learned thesis library of the monitor's test helpers (tests/service/plant_flights.h).
add_executable(augur_telemetry_fuzz_tests telemetry_fuzz_test.cpp)
target_include_directories(augur_telemetry_fuzz_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/service ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur_telemetry_fuzz_tests PRIVATE AUGUR_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(augur_telemetry_fuzz_tests PRIVATE augur::node augur::library_learning augur::plant GTest::gtest_main)
gtest_discover_tests(augur_telemetry_fuzz_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
