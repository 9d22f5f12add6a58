# SPDX-License-Identifier: BSD-3-Clause
# marco::planner — roadmap, connection checks, search, pruning and smoothing [6].
marco_add_library(planner
  SOURCES src/PlannerParams.cpp src/GridTransforms.cpp src/CollisionMap.cpp src/Passages.cpp src/MedialAxis.cpp src/Roadmap.cpp
          src/GraphSearch.cpp src/PathPost.cpp src/Planner.cpp src/ShortestPath.cpp
          src/SyntheticBuilding.cpp
  PUBLIC_DEPS marco::map marco::core mrpt::maps)

marco_add_tests(planner
  SOURCES tests/CollisionMap_unittest.cpp tests/MedialAxis_unittest.cpp tests/Planner_unittest.cpp
          tests/PathPost_unittest.cpp tests/Preparation_unittest.cpp tests/CoarseAxis_unittest.cpp
          tests/GridTransforms_unittest.cpp
  DEPS marco::planner opencv_core opencv_imgproc)
if(TARGET marco_planner_tests)
  # OpenCV is the reference the grid transforms are held to
  target_include_directories(marco_planner_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_include_directories(marco_planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()
