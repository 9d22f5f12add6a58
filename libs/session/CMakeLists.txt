# SPDX-License-Identifier: BSD-3-Clause
# marco::session — a navigator session on its own thread: the robot connection, the control
# loop, the navigator and a planning worker; commands in, snapshots and events out; direct
# control (keys, joystick) over its commands.
find_package(Threads REQUIRED)
marco_add_library(session
  SOURCES src/PlanningWorker.cpp src/Session.cpp src/SessionOutput.cpp
  PUBLIC_DEPS marco::control marco::navigator marco::localize marco::connect marco::camera marco::pacing marco::planner marco::map Threads::Threads
  PRIVATE_DEPS marco::rawlog marco::core)

marco_add_tests(session
  SOURCES tests/Session_unittest.cpp tests/SessionMap_unittest.cpp tests/SessionOutput_unittest.cpp
          tests/ParamRanges_unittest.cpp tests/SessionReplay_unittest.cpp
          tests/SessionLocalization_unittest.cpp
  DEPS marco::session marco::sim marco::ptu marco::control marco::rawlog)
