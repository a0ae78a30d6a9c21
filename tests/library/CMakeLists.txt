add_executable(augur_library_tests
  library_test.cpp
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
