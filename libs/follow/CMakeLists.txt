# SPDX-License-Identifier: BSD-3-Clause
# marco::follow — following the planner's smoothed curve: pure pursuit, the thesis' control
# points, MRPT's reactive navigator; the follower as a behaviour; what braking is.
marco_add_library(follow
  SOURCES src/SpeedProfile.cpp src/PurePursuit.cpp src/Braking.cpp src/Failure.cpp src/ReactiveFollower.cpp src/FollowPath.cpp src/NavInterface.cpp
  PUBLIC_DEPS marco::core marco::robot marco::behaviour mrpt::math mrpt::poses
  PRIVATE_DEPS mrpt::nav mrpt::kinematics mrpt::maps)

marco_add_tests(follow
  SOURCES tests/PurePursuit_unittest.cpp tests/ReactiveFollower_unittest.cpp tests/Braking_unittest.cpp tests/NavInterface_unittest.cpp
  DEPS marco::follow marco::evaluation marco::planner marco::sim mrpt::nav)
