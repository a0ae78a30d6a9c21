# The vocabulary every component shares: the error type here, the DDS wire types and
# the stored protobuf formats as they arrive.
add_library(augur_status INTERFACE)
add_library(augur::status ALIAS augur_status)
target_include_directories(augur_status INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
