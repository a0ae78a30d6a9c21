cmake_minimum_required(VERSION 3.25)
project(augur VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "On-line fault detection and recognition for aircraft telemetry")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Release builds at -O2, as RelWithDebInfo does: at -O3 GCC 12 warns falsely inside
# std::string (-Wrestrict), which -Werror would make an error.
string(REPLACE "-O3" "-O2" CMAKE_C_FLAGS_RELEASE "${CMAKE_C_FLAGS_RELEASE}")
string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

option(AUGUR_WERROR "Treat compiler warnings as errors" OFF)
set(AUGUR_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(AUGUR_BUILD_TESTS "Build the tests" ON)
option(AUGUR_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Every executable of every component lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(AUGUR_WERROR)
  add_compile_options(-Werror)
endif()
if(AUGUR_SANITIZE)
  add_compile_options(-fsanitize=${AUGUR_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${AUGUR_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(base)
add_subdirectory(idl)
add_subdirectory(reasoning)
add_subdirectory(plant)
add_subdirectory(library-db)
add_subdirectory(service)
add_subdirectory(eval)
add_subdirectory(clients)

# Who may depend on whom (README "Architecture"): a forbidden edge stops the configuration.
include(cmake/AugurLayering.cmake)
set(augur_dds CycloneDDS::ddsc)
set(augur_stores SQLite::SQLite3 protobuf::libprotobuf)
augur_forbid(augur_base ${augur_dds} ${augur_stores} Eigen3::Eigen)
augur_forbid(augur_reasoning ${augur_dds} ${augur_stores})
augur_forbid(augur_plant ${augur_dds} ${augur_stores})
augur_forbid(augur_library ${augur_dds} augur_plant)
augur_forbid(augur_library_model ${augur_dds} SQLite::SQLite3 augur_plant)
augur_forbid(augur_monitor ${augur_dds} SQLite::SQLite3 augur_library augur_plant PkgConfig::NCURSESW)
augur_forbid(augur_evaluation ${augur_dds})
augur_forbid(augur_client_model ${augur_dds} PkgConfig::NCURSESW augur_monitor augur_plant)
augur_forbid(augur_console_view ${augur_dds} PkgConfig::NCURSESW augur_monitor augur_plant)
augur_forbid(augur_telemetry_writer augur_monitor augur_plant)
augur_forbid(augur-replay augur_monitor augur_plant)

if(AUGUR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
