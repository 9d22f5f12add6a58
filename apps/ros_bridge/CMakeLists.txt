# SPDX-License-Identifier: BSD-3-Clause
# marco-ros-bridge: one robot on a ROS 1 graph (built only where ROS 1 is installed).
add_executable(marco-ros-bridge main.cpp BridgeNode.cpp)
target_include_directories(marco-ros-bridge SYSTEM PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(marco-ros-bridge PRIVATE marco_cli_common marco::rosbridge marco::session
                      marco::ui marco::core marco_warnings)
target_compile_definitions(marco-ros-bridge PRIVATE MARCO_VERSION="${PROJECT_VERSION}")
install(TARGETS marco-ros-bridge RUNTIME DESTINATION bin)
