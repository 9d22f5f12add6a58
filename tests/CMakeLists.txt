# SPDX-License-Identifier: BSD-3-Clause
# Integration tests: the tools as a user runs them.
add_executable(marco_cli_tests cli/MarcoCli_test.cpp cli/MapsCli_test.cpp)
target_link_libraries(marco_cli_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      opencv_core opencv_imgcodecs marco_warnings)
target_include_directories(marco_cli_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(marco_cli_tests PRIVATE
  MARCO_BIN="$<TARGET_FILE:marco>"
  MARCO_SIM_BIN="$<TARGET_FILE:marco-sim>"
  MARCO_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  MARCO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  MARCO_MRPT_DATASETS_DIR="/usr/share/mrpt/datasets")
add_dependencies(marco_cli_tests marco marco-sim)
gtest_discover_tests(marco_cli_tests DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
