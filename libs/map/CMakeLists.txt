# SPDX-License-Identifier: BSD-3-Clause
# marco::map — the world model, every map format, and rasterisation to an occupancy grid.
set(MARCO_MAP_PARSER_SOURCES
  src/World.cpp src/ThesisFormat.cpp src/AriaFormat.cpp src/Geometry.cpp src/ImageProbe.cpp
  src/Conversion.cpp)
marco_add_library(map
  SOURCES ${MARCO_MAP_PARSER_SOURCES} src/GridFiles.cpp src/MapLoader.cpp src/Rasterizer.cpp
          src/DistanceField.cpp
  PUBLIC_DEPS marco::core mrpt::maps mrpt::math mrpt::poses
  PRIVATE_DEPS mrpt::io mrpt::serialization opencv_core opencv_imgproc opencv_imgcodecs Boost::boost)
target_include_directories(marco_map SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

marco_add_tests(map
  SOURCES
    tests/ThesisFormat_unittest.cpp
    tests/AriaFormat_unittest.cpp
    tests/GridFiles_unittest.cpp
    tests/Rasterizer_unittest.cpp
    tests/Geometry_unittest.cpp
    tests/MapLoader_unittest.cpp
    tests/SampleMaps_unittest.cpp
    tests/ThesisLimits_unittest.cpp
    tests/GridLimits_unittest.cpp
    tests/AriaWriter_unittest.cpp
    tests/DistanceField_unittest.cpp
  DEPS marco::map mrpt::io mrpt::serialization opencv_core opencv_imgproc opencv_imgcodecs)
if(TARGET marco_map_tests)
  target_include_directories(marco_map_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

if(MARCO_BUILD_FUZZERS AND MARCO_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
