# augur-c-publisher: the plain-C example of a third-party Telemetry publisher. C11 and
# the wire only (augur::wire: the idlc types and the shared QoS) with Cyclone's C API;
# the project's warnings apply (-Wall -Wextra ..., -Werror under AUGUR_WERROR).
add_executable(augur-c-publisher augur_c_publisher.c)
set_target_properties(augur-c-publisher PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(augur-c-publisher PRIVATE augur::wire)
