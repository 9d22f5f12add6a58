# SPDX-License-Identifier: BSD-3-Clause
# Integration tests: the tools as a user runs them. Each test binary knows where the tools, the
# maps, the configurations and MRPT's datasets are, and is built after the tools.
function(marco_add_cli_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                        ${ARG_DEPS} marco_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE
    MARCO_BIN="$<TARGET_FILE:marco>"
    MARCO_SIM_BIN="$<TARGET_FILE:marco-sim>"
    MARCO_PTU_BRIDGE_BIN="$<TARGET_FILE:marco-ptu-bridge>"
    MARCO_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
    MARCO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    MARCO_README="${PROJECT_SOURCE_DIR}/README.md"
    MARCO_MRPT_DATASETS_DIR="/usr/share/mrpt/datasets")
  add_dependencies(${name} marco marco-sim marco-ptu-bridge)
  marco_use_pch(${name} test)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROPERTIES LABELS cli)
endfunction()

marco_add_cli_tests(marco_cli_tests SOURCES cli/MarcoCli_test.cpp cli/MapsCli_test.cpp cli/SonarCli_test.cpp
                    DEPS opencv_core opencv_imgcodecs)

# What a new user meets: help, progress, replay, exit codes, missions' INI rules and outputs.
# The terminal progress is compiled in, to drive it with an injected clock.
marco_add_cli_tests(marco_cli_ux_tests
                    SOURCES cli/CliUx_test.cpp ${PROJECT_SOURCE_DIR}/apps/marco/TerminalProgress.cpp
                    DEPS marco::core marco::rawlog opencv_core opencv_imgcodecs)
target_include_directories(marco_cli_ux_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/marco)

# Missions over the Pioneer protocol against marco-sim on loopback.
marco_add_cli_tests(marco_pioneer_cli_tests SOURCES cli/PioneerCli_test.cpp)

# marco-ptu-bridge's options and its clean stop (the bridge itself is tested in libs/bridge).
marco_add_cli_tests(marco_ptu_bridge_cli_tests SOURCES cli/PtuBridgeCli_test.cpp)

# Pan-tilt heads: marco-sim's beside its robot, driven by the Directed Perception driver and by
# `marco ptu`.
marco_add_cli_tests(marco_head_cli_tests SOURCES cli/HeadCli_test.cpp
                    DEPS marco::connect marco::comms)

# The window in a real X server (Xvfb), driven with xdotool; screenshots kept in the build tree.
if(TARGET marco-navigator)
  add_executable(marco_gui_tests gui/Navigator_test.cpp gui/Dialogs_test.cpp
                 gui/Localization_test.cpp)
  target_link_libraries(marco_gui_tests PRIVATE GTest::gtest GTest::gtest_main
                        nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_imgproc
                        marco_warnings)
  target_include_directories(marco_gui_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(marco_gui_tests PRIVATE
    MARCO_NAVIGATOR_BIN="$<TARGET_FILE:marco-navigator>"
    MARCO_BIN="$<TARGET_FILE:marco>"
    MARCO_SIM_BIN="$<TARGET_FILE:marco-sim>"
    MARCO_README="${PROJECT_SOURCE_DIR}/README.md"
    MARCO_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
    MARCO_GUI_OUTPUT_DIR="${CMAKE_BINARY_DIR}/gui-screenshots")
  add_dependencies(marco_gui_tests marco-navigator marco marco-sim)
  gtest_discover_tests(marco_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300
                       RUN_SERIAL TRUE)
endif()

# marco-ros-bridge on a real ROS graph: a rosmaster per test (ctest runs each in a process of its
# own) on a free loopback port, roscpp clients, marco-sim, rosbag.
if(TARGET marco-ros-bridge)
  add_executable(marco_ros_tests ros/RosBridge_test.cpp)
  target_link_libraries(marco_ros_tests PRIVATE GTest::gtest PkgConfig::MARCO_ROS marco::map
                        marco_cli_common marco_warnings)
  target_compile_definitions(marco_ros_tests PRIVATE
    MARCO_ROS_BRIDGE_BIN="$<TARGET_FILE:marco-ros-bridge>"
    MARCO_BIN="$<TARGET_FILE:marco>"
    MARCO_SIM_BIN="$<TARGET_FILE:marco-sim>"
    MARCO_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
    MARCO_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
    MARCO_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(marco_ros_tests marco-ros-bridge marco-sim marco)
  gtest_discover_tests(marco_ros_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros TIMEOUT 120)
endif()

# Installing and packaging: cmake --install into a scratch prefix with a consumer project built
# on it (find_package(marco)), and make package's .deb looked into and run from a scratch root.
add_test(NAME Package.InstallsAndAProjectOfSomeoneElsesBuildsOnIt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer)
add_test(NAME Package.TheDebHoldsTheToolsAndTheDataAndRunsUnpacked
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Package.InstallsAndAProjectOfSomeoneElsesBuildsOnIt
                     Package.TheDebHoldsTheToolsAndTheDataAndRunsUnpacked
                     PROPERTIES LABELS package TIMEOUT 600)
