# SPDX-License-Identifier: BSD-3-Clause
# marco::evaluation — measuring a run: trajectory, deviation from the planned curves, braking,
# clearance, behaviour shares (the missions' report), and a follower's trial on its own (the
# follow benchmark).
marco_add_library(evaluation
  SOURCES src/Measures.cpp src/Trial.cpp
  PUBLIC_DEPS marco::follow marco::map marco::robot mrpt::math mrpt::poses)

marco_add_tests(evaluation
  SOURCES tests/Measures_unittest.cpp
  DEPS marco::evaluation marco::sim marco::follow)
