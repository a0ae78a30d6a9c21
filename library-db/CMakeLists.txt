# The mask library: the SQLite store, its schema and migrations, validation, priority
# rules, the exchange files, and the augur-library tool.
find_package(SQLite3 REQUIRED)

add_library(augur_library
  src/sqlite.cpp
  src/file_errors.cpp
  src/schema.cpp
  src/model_rows.cpp
  src/model_validation.cpp
  src/model_counts.cpp
  src/rule_features.cpp
  src/library.cpp
  src/priority_rules.cpp
  src/exchange.cpp
  src/library_reader.cpp)
add_library(augur::library ALIAS augur_library)
target_include_directories(augur_library PUBLIC include PRIVATE src)
target_link_libraries(augur_library PUBLIC augur::base augur::library_proto augur::reasoning
                      PRIVATE SQLite::SQLite3)

# Learning models from recordings and plant scenarios: the only part that needs the plant.
add_library(augur_library_learning src/learning.cpp)
add_library(augur::library_learning ALIAS augur_library_learning)
target_link_libraries(augur_library_learning PUBLIC augur::library augur::plant)

add_executable(augur-library tool/main.cpp tool/store_commands.cpp tool/learning_commands.cpp)
target_link_libraries(augur-library PRIVATE augur::library augur::library_learning)
install(TARGETS augur-library RUNTIME DESTINATION bin)
