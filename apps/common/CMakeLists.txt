# SPDX-License-Identifier: BSD-3-Clause
# What the command line tools share: exit codes, parsing with one --help layout, errors as
# messages, a clean stop on signals, child processes (marco, marco-sim, marco-ptu-bridge,
# marco-ros-bridge).
add_library(marco_cli_common STATIC CommandLine.cpp ChildProcess.cpp)
target_include_directories(marco_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(marco_cli_common SYSTEM PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(marco_cli_common PUBLIC marco::core PRIVATE marco_warnings)
marco_use_pch(marco_cli_common tool)
