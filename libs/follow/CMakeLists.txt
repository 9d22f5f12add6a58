# SPDX-License-Identifier: BSD-3-Clause
# marco::follow — following the planner's smoothed curve [6], and measuring a follower in the
# simulator (the trials of the benchmark and the missions).
marco_add_library(follow
  SOURCES src/SpeedProfile.cpp src/PurePursuit.cpp src/Braking.cpp src/Trial.cpp src/ReactiveFollower.cpp src/FollowPath.cpp
  PUBLIC_DEPS marco::core marco::robot marco::behaviour marco::sim mrpt::math mrpt::poses
  PRIVATE_DEPS mrpt::nav)

marco_add_tests(follow
  SOURCES tests/PurePursuit_unittest.cpp tests/ReactiveFollower_unittest.cpp tests/Trial_unittest.cpp
  DEPS marco::follow marco::planner marco::sim)
