# augur-console, the operator console (issue 7). Three layers, so DDS and the terminal
# stay at the edge:
# - augur_console_model: DDS-free and terminal-free: the records, FleetView, the
#   events and their --follow lines, the views drawn into a Screen, the JSON report,
#   the key handling (the tests use it with an in-memory screen);
# - augur_console_wire: the DDS edge: the wire copied into records, the subscriber;
# - the executable: the terminal (ncursesw, in a library of its own so its compile
#   flags stay there), the three modes and main.
add_library(augur_console_model STATIC
  records.cpp
  text.cpp
  events.cpp
  fleet_view.cpp
  memory_screen.cpp
  layout.cpp
  sparkline.cpp
  ui_state.cpp
  render.cpp
  json_report.cpp)
add_library(augur::console_model ALIAS augur_console_model)
target_include_directories(augur_console_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augur_console_model PUBLIC augur::base)

add_library(augur_console_wire STATIC wire_copy.cpp console_subscriber.cpp)
add_library(augur::console_wire ALIAS augur_console_wire)
target_link_libraries(augur_console_wire PUBLIC augur::console_model augur::wire)

find_package(PkgConfig REQUIRED)
pkg_check_modules(NCURSESW REQUIRED IMPORTED_TARGET ncursesw)
add_library(augur_console_curses STATIC curses_screen.cpp)
target_link_libraries(augur_console_curses PUBLIC augur::console_model PRIVATE PkgConfig::NCURSESW)

add_executable(augur-console main.cpp batch_modes.cpp interactive.cpp)
target_link_libraries(augur-console PRIVATE augur::console_wire augur_console_curses)
install(TARGETS augur-console RUNTIME DESTINATION bin)
