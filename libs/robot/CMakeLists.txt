# SPDX-License-Identifier: BSD-3-Clause
# marco::robot — the one robot interface (simulator, Pioneer protocol, replay) and the
# Pioneer 2-DX's geometry [1, 4]; no transport, no GUI.
marco_add_library(robot
  SOURCES src/Robot.cpp src/NavInterface.cpp
  PUBLIC_DEPS mrpt::poses mrpt::nav mrpt::kinematics mrpt::maps
  PRIVATE_DEPS marco::core)

marco_add_tests(robot
  SOURCES tests/NavInterface_unittest.cpp tests/Pioneer2DX_unittest.cpp tests/Robot_unittest.cpp
  DEPS marco::robot)
