# SPDX-License-Identifier: BSD-3-Clause
# marco::control — direct control of the robot and its pan-tilt head by keys or joystick [4].
marco_add_library(control
  SOURCES src/DirectControl.cpp
  PUBLIC_DEPS marco::robot marco::core)

marco_add_tests(control
  SOURCES tests/DirectControl_unittest.cpp
  DEPS marco::control marco::sim)
