add_subdirectory(plant)
if(AUGUR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
