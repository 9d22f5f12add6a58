# SPDX-License-Identifier: BSD-3-Clause
# marco::behaviour — fuzzy behaviours and their blending, after Saphira [5].
marco_add_library(behaviour
  SOURCES src/Fuzzy.cpp src/Behaviours.cpp src/Engine.cpp
  PUBLIC_DEPS marco::robot marco::core)

marco_add_tests(behaviour
  SOURCES tests/Behaviour_unittest.cpp
  DEPS marco::behaviour marco::sim)
