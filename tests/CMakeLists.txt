# A test that runs Augur's programs as processes (tests/support/augur_system.h): their
# paths, the loopback configuration, and a build dependency on each.
function(augur_test_uses_processes target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${target} PRIVATE
    AUGUR_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml"
    AUGUR_PLANT_BIN="$<TARGET_FILE:augur-plant>"
    AUGUR_LIBRARY_BIN="$<TARGET_FILE:augur-library>"
    AUGUR_SERVICE_BIN="$<TARGET_FILE:augur-service>"
    AUGUR_CONSOLE_BIN="$<TARGET_FILE:augur-console>"
    AUGUR_REPLAY_BIN="$<TARGET_FILE:augur-replay>"
    AUGUR_C_PUBLISHER_BIN="$<TARGET_FILE:augur-c-publisher>")
  add_dependencies(${target} augur-plant augur-library augur-service augur-console augur-replay augur-c-publisher)
endfunction()

add_subdirectory(base)
add_subdirectory(plant)
add_subdirectory(reasoning)
add_subdirectory(library)
add_subdirectory(service)
add_subdirectory(eval)
add_subdirectory(node)
add_subdirectory(dds)
add_subdirectory(clients)
add_subdirectory(clients-publishers)
add_subdirectory(e2e)
add_subdirectory(fuzz)
add_subdirectory(deploy)
if(AUGUR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
