# clients/: what operators and integrators run (clients/README.md). Each client is a
# folder of its own with its CMakeLists.txt, added here.
add_subdirectory(common)
add_subdirectory(publishing)
add_subdirectory(console)
add_subdirectory(replay)
add_subdirectory(c-publisher)
