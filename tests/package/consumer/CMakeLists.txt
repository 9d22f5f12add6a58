# SPDX-License-Identifier: BSD-3-Clause
# A project of someone else's on the installed libraries (tests/package/install_test.sh).
cmake_minimum_required(VERSION 3.16)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(marco 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE marco::planner marco::map)
