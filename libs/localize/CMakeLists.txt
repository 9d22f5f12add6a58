# SPDX-License-Identifier: BSD-3-Clause
# marco::localize — where the robot really is: Monte Carlo localisation on the known map with
# MRPT's particle filter, from the odometry and the sonar ring.
marco_add_library(localize
  SOURCES src/SonarScan.cpp src/Localizer.cpp src/LocalizedRobot.cpp src/OfflineLocalization.cpp
  PUBLIC_DEPS marco::core marco::map marco::robot mrpt::obs mrpt::poses mrpt::maps
  PRIVATE_DEPS marco::pacing mrpt::slam mrpt::bayes mrpt::random)

marco_add_tests(localize
  SOURCES tests/SonarScan_unittest.cpp tests/Localizer_unittest.cpp tests/OfflineLocalization_unittest.cpp
  DEPS marco::localize marco::sim marco::planner marco::follow marco::rawlog)
