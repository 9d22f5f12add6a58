# SPDX-License-Identifier: BSD-3-Clause
# marco::follow — following the planner's smoothed curve [6].
marco_add_library(follow
  SOURCES src/PurePursuit.cpp
  PUBLIC_DEPS marco::core mrpt::math mrpt::poses)

marco_add_tests(follow
  SOURCES tests/PurePursuit_unittest.cpp
  DEPS marco::follow marco::planner marco::sim)
