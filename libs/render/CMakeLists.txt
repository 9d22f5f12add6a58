# SPDX-License-Identifier: BSD-3-Clause
# marco::render — images of maps (and, later, of plans) with OpenCV, for files and reports.
marco_add_library(render
  SOURCES src/MapCanvas.cpp src/PlanImage.cpp
  PUBLIC_DEPS marco::map marco::planner opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
target_include_directories(marco_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

marco_add_tests(render
  SOURCES tests/MapCanvas_unittest.cpp tests/Layers_unittest.cpp
  DEPS marco::render)
