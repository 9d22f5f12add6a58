# SPDX-License-Identifier: BSD-3-Clause
# marco::robot — the one robot interface (simulator, Pioneer protocol, replay) and the
# Pioneer 2-DX's geometry; no transport, no GUI, no navigation.
marco_add_library(robot
  SOURCES src/Robot.cpp src/PanTilt.cpp src/FreshSonars.cpp
  PUBLIC_DEPS mrpt::poses mrpt::math
  PRIVATE_DEPS marco::core)

marco_add_tests(robot
  SOURCES tests/Pioneer2DX_unittest.cpp tests/Robot_unittest.cpp
  DEPS marco::robot)
