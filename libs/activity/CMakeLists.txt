# SPDX-License-Identifier: BSD-3-Clause
# marco::activity — Lua 5.4 activities, sandboxed, one coroutine each, stepped by the control
# loop [5].
marco_add_library(activity
  SOURCES src/Activity.cpp src/PatternMatcher.cpp src/Patterns.cpp
  PUBLIC_DEPS marco::robot marco::core
  PRIVATE_DEPS ${LUA_LIBRARIES})
target_include_directories(marco_activity SYSTEM PRIVATE ${LUA_INCLUDE_DIR})

marco_add_tests(activity
  SOURCES tests/Activity_unittest.cpp tests/ActivityLimits_unittest.cpp
          tests/PatternMatch_unittest.cpp
  DEPS marco::activity)
if(TARGET marco_activity_tests)
  # PatternMatch_unittest compares with the real string library in a state of its own
  target_include_directories(marco_activity_tests SYSTEM PRIVATE ${LUA_INCLUDE_DIR})
  target_link_libraries(marco_activity_tests PRIVATE ${LUA_LIBRARIES})
  target_compile_definitions(marco_activity_tests PRIVATE MARCO_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
endif()
