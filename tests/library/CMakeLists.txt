add_executable(augur_library_tests
  library_test.cpp
  library_reader_test.cpp
  model_mutation_test.cpp
  file_errors_test.cpp
  priority_rules_test.cpp
  learning_test.cpp
  tool_test.cpp)
# The tests reach into the private schema and row layer to build old files by hand.
target_include_directories(augur_library_tests PRIVATE ${PROJECT_SOURCE_DIR}/library-db/src
                           ${PROJECT_SOURCE_DIR}/tests/support)
find_package(SQLite3 REQUIRED)
target_link_libraries(augur_library_tests PRIVATE augur::library augur::library_learning
                      SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(augur_library_tests PRIVATE
  AUGUR_LIBRARY_BIN="$<TARGET_FILE:augur-library>" AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>")
add_dependencies(augur_library_tests augur-library augur-plant)
gtest_discover_tests(augur_library_tests DISCOVERY_TIMEOUT 60)

# augur-service loading a library with a bad model, as a process (tests/support/augur_system.h).
add_executable(augur_library_service_tests service_load_test.cpp)
target_include_directories(augur_library_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/library)
target_link_libraries(augur_library_service_tests PRIVATE augur::wire SQLite::SQLite3 GTest::gtest_main)
augur_test_uses_processes(augur_library_service_tests)
gtest_discover_tests(augur_library_service_tests TEST_PREFIX "library.service." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 90)
