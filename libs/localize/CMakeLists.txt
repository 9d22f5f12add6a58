# SPDX-License-Identifier: BSD-3-Clause
# marco::localize — where the robot really is: Monte Carlo localisation on the known map with
# MRPT's particle filter, from the odometry and the sonar ring; MRPT's pf-localization program
# run beside it on a recording (PfLocalization.h).
marco_add_library(localize
  SOURCES src/SonarScan.cpp src/Localizer.cpp src/LocalizedRobot.cpp src/OfflineLocalization.cpp
  src/PfLocalization.cpp src/CoarseGrid.cpp
  PUBLIC_DEPS marco::core marco::map marco::robot marco::rawlog mrpt::obs mrpt::poses mrpt::maps
  PRIVATE_DEPS marco::pacing mrpt::slam mrpt::bayes mrpt::random mrpt::io mrpt::serialization)

marco_add_tests(localize
  SOURCES tests/SonarScan_unittest.cpp tests/Localizer_unittest.cpp tests/OfflineLocalization_unittest.cpp
    tests/PfLocalization_unittest.cpp
  DEPS marco::localize marco::sim marco::planner marco::follow marco::rawlog)
