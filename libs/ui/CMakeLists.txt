# SPDX-License-Identifier: BSD-3-Clause
# marco::ui — what the navigator window shows and asks, without wx: the goal's flow (plan,
# follow or plan again, save the picture), which menus and buttons apply, the new messages.
# The window (apps/navigator) draws these and posts the commands they return.
marco_add_library(ui
  SOURCES src/GoalFlow.cpp src/KeysHelp.cpp src/NavigatorSettings.cpp src/WindowState.cpp
  PUBLIC_DEPS marco::session marco::control marco::planner marco::localize marco::core
  PRIVATE_DEPS marco::behaviour marco::camera)

marco_add_tests(ui
  SOURCES tests/GoalFlow_unittest.cpp tests/NavigatorSettings_unittest.cpp
          tests/WindowState_unittest.cpp
  DEPS marco::ui marco::mission)
if(MARCO_BUILD_TESTS)
  target_include_directories(marco_ui_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/session/tests)
endif()
