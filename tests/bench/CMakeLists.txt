find_package(benchmark REQUIRED)
add_executable(augur-bench-plant plant_bench.cpp)
target_link_libraries(augur-bench-plant PRIVATE augur::plant benchmark::benchmark)
