# augur-eval: flies the plant in-process through the service's core, the same decisions
# as the live service, and measures them (reports, SVG plots). A tool of its own: the
# service links nothing of it.
find_package(Threads REQUIRED)
add_library(augur_evaluation evaluation.cpp campaign.cpp report.cpp svg.cpp)
add_library(augur::evaluation ALIAS augur_evaluation)
target_include_directories(augur_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augur_evaluation PUBLIC augur::monitor augur::library_learning augur::plant Threads::Threads)
add_executable(augur-eval main.cpp commands.cpp recognize_command.cpp campaign_command.cpp)
target_link_libraries(augur-eval PRIVATE augur::evaluation)
