# What every operator console shares, the terminal's and a browser's alike, in two
# layers so DDS stays at the edge:
# - augur_client_model: DDS-free and terminal-free: the records of the service's
#   outputs, FleetView (what a console knows of the fleet and its services), the
#   events and their --follow lines, the JSON report, text made safe to show;
# - augur_client_wire: the DDS edge: the wire copied into records, the subscriber.
add_library(augur_client_model STATIC records.cpp text.cpp events.cpp fleet_view.cpp json_report.cpp)
add_library(augur::client_model ALIAS augur_client_model)
target_include_directories(augur_client_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augur_client_model PUBLIC augur::base)

add_library(augur_client_wire STATIC wire_copy.cpp console_subscriber.cpp)
add_library(augur::client_wire ALIAS augur_client_wire)
target_link_libraries(augur_client_wire PUBLIC augur::client_model augur::wire)
