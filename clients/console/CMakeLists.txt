# augur-console, the operator console in a terminal, on the shared client model
# (clients/common). Its own layers, so the terminal stays at the edge:
# - augur_console_view: terminal-free: the views drawn into a Screen, the layout,
#   the sparklines, the key handling (the tests use it with an in-memory screen);
# - the executable: the terminal (ncursesw, in a library of its own so its compile
#   flags stay there), the three modes and main.
add_library(augur_console_view STATIC memory_screen.cpp layout.cpp sparkline.cpp ui_state.cpp render.cpp)
add_library(augur::console_view ALIAS augur_console_view)
target_include_directories(augur_console_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augur_console_view PUBLIC augur::client_model)

find_package(PkgConfig REQUIRED)
pkg_check_modules(NCURSESW REQUIRED IMPORTED_TARGET ncursesw)
add_library(augur_console_curses STATIC curses_screen.cpp)
target_link_libraries(augur_console_curses PUBLIC augur::console_view PRIVATE PkgConfig::NCURSESW)

add_executable(augur-console main.cpp batch_modes.cpp interactive.cpp)
target_link_libraries(augur-console PRIVATE augur::client_wire augur_console_curses)
install(TARGETS augur-console RUNTIME DESTINATION bin)
