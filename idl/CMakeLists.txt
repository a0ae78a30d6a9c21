# The vocabulary every component shares: the error type here, the DDS wire types and
# the stored protobuf formats as they arrive.
add_library(augur_status INTERFACE)
add_library(augur::status ALIAS augur_status)
target_include_directories(augur_status INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The library's exchange format. Generated code is compiled without our warnings and
# its headers are included as system headers, so -Werror applies to our code only.
find_package(Protobuf 3.21 REQUIRED)
add_library(augur_library_proto library.proto)
add_library(augur::library_proto ALIAS augur_library_proto)
set(proto_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${proto_out}/augur/idl)
protobuf_generate(TARGET augur_library_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${proto_out}/augur/idl)
target_include_directories(augur_library_proto SYSTEM PUBLIC ${proto_out})
target_link_libraries(augur_library_proto PUBLIC protobuf::libprotobuf)
target_compile_options(augur_library_proto PRIVATE -w)
