find_package(benchmark REQUIRED)
add_executable(augur-bench-plant plant_bench.cpp)
target_link_libraries(augur-bench-plant PRIVATE augur::plant benchmark::benchmark)
add_executable(augur-bench-reasoning reasoning_bench.cpp)
target_link_libraries(augur-bench-reasoning PRIVATE augur::reasoning augur::plant benchmark::benchmark)
add_executable(augur-bench-monitor monitor_bench.cpp)
target_link_libraries(augur-bench-monitor PRIVATE augur::monitor augur::library_learning augur::plant benchmark::benchmark)

# augur-bench-ingest (not Google Benchmark): the augur-service process over Cyclone DDS on
# the loopback-only configuration, fed and watched by the bench; ddsperf beside it.
find_package(Threads REQUIRED)
find_program(AUGUR_DDSPERF ddsperf)
if(NOT AUGUR_DDSPERF)
  set(AUGUR_DDSPERF /usr/bin/ddsperf)
endif()
add_executable(augur-bench-ingest ingest_bench.cpp)
target_include_directories(augur-bench-ingest PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(augur-bench-ingest PRIVATE
  AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
  AUGUR_SERVICE_BIN="$<TARGET_FILE:augur-service>"
  AUGUR_LIBRARY_BIN="$<TARGET_FILE:augur-library>"
  AUGUR_DDSPERF_BIN="${AUGUR_DDSPERF}")
target_link_libraries(augur-bench-ingest PRIVATE augur::plant augur::wire Threads::Threads)
add_dependencies(augur-bench-ingest augur-service augur-library)
