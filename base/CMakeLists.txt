# The common vocabulary of every component (DESIGN §2): Status / Result, the tools'
# options and exit codes, the JSON writer, atomic files, text from outside made safe to
# print, numbers as text, the recording format and its reader, the telemetry channel
# names. No DDS, no protobuf, no SQLite: the engine
# depends on this and Eigen alone.
add_library(augur_base STATIC src/number_text.cpp src/printable.cpp src/recording.cpp)
add_library(augur::base ALIAS augur_base)
target_include_directories(augur_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(augur_base PUBLIC AUGUR_VERSION="${PROJECT_VERSION}")
