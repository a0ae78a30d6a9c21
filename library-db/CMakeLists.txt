# The mask library: the models and rules as values (validation, counts, rule features,
# priority lists, the snapshot a service runs: no SQLite, what the service's core may
# use), the SQLite store (schema and migrations, the reader that makes snapshots), the
# exchange files, and the augur-library tool.
find_package(SQLite3 REQUIRED)

add_library(augur_library_model
  src/model_validation.cpp
  src/model_counts.cpp
  src/model_reading.cpp
  src/rule_features.cpp
  src/priority_rules.cpp)
add_library(augur::library_model ALIAS augur_library_model)
target_include_directories(augur_library_model PUBLIC include PRIVATE src)
target_link_libraries(augur_library_model PUBLIC augur::base augur::library_proto augur::reasoning)

add_library(augur_library
  src/sqlite.cpp
  src/file_errors.cpp
  src/schema.cpp
  src/model_rows.cpp
  src/library.cpp
  src/exchange.cpp
  src/library_reader.cpp)
add_library(augur::library ALIAS augur_library)
target_include_directories(augur_library PUBLIC include PRIVATE src)
target_link_libraries(augur_library PUBLIC augur::library_model PRIVATE SQLite::SQLite3)

# Learning models from recordings and plant scenarios: the only part that needs the plant.
add_library(augur_library_learning src/learning.cpp)
add_library(augur::library_learning ALIAS augur_library_learning)
target_link_libraries(augur_library_learning PUBLIC augur::library augur::plant)

add_executable(augur-library tool/main.cpp tool/store_commands.cpp tool/learning_commands.cpp)
target_link_libraries(augur-library PRIVATE augur::library augur::library_learning)
install(TARGETS augur-library RUNTIME DESTINATION bin)
