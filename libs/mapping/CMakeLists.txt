# SPDX-License-Identifier: BSD-3-Clause
# marco::mapping — maps built from the sonar ring (MRPT's cone insertion into an occupancy
# grid), from a recording or live, and scored against the true map.
marco_add_library(mapping
  SOURCES src/SonarMapper.cpp src/MapScore.cpp src/RawlogMapping.cpp src/Frontier.cpp src/OdometryCalibration.cpp
  PUBLIC_DEPS marco::core marco::map marco::robot marco::rawlog marco::localize mrpt::maps mrpt::obs
  PRIVATE_DEPS mrpt::poses)

marco_add_tests(mapping
  SOURCES tests/SonarMapper_unittest.cpp tests/Frontier_unittest.cpp
          tests/OdometryCalibration_unittest.cpp
  DEPS marco::mapping marco::sim)
