# SPDX-License-Identifier: BSD-3-Clause
# marco::mission — INI missions run headless: plan, follow, behaviours, activity; the report,
# the image and the rawlog [5, 6].
marco_add_library(mission
  SOURCES src/MissionSpec.cpp src/Mission.cpp src/HeadCamera.cpp src/Report.cpp
  PUBLIC_DEPS marco::core marco::camera marco::activity marco::map marco::planner marco::follow marco::evaluation marco::navigator marco::sim marco::localize marco::mapping nlohmann_json::nlohmann_json
  PRIVATE_DEPS marco::connect marco::rawlog marco::render mrpt::config)

marco_add_tests(mission
  SOURCES tests/Mission_unittest.cpp tests/MissionActivityLimits_unittest.cpp
          tests/MissionImage_unittest.cpp tests/NamedGoals_unittest.cpp
          tests/MissionHead_unittest.cpp
  DEPS marco::mission marco::render marco::rawlog opencv_core opencv_imgcodecs)
if(TARGET marco_mission_tests)
  target_compile_definitions(marco_mission_tests PRIVATE MARCO_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
endif()
