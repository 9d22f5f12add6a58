# SPDX-License-Identifier: BSD-3-Clause
# marco::rosbridge — MARCO's robot, map and navigation as standard ROS 1 messages, and cmd_vel's
# watchdog: what marco-ros-bridge publishes, as pure functions tested without a master. Built
# only where ROS 1 is installed (PkgConfig::MARCO_ROS: roscpp, tf2_ros and the common messages).
marco_add_library(rosbridge
  SOURCES src/Frames.cpp src/Messages.cpp src/VelocityWatchdog.cpp
  PUBLIC_DEPS marco::robot marco::map PkgConfig::MARCO_ROS mrpt::maps opencv_core
  PRIVATE_DEPS mrpt::math)

marco_add_tests(rosbridge
  SOURCES tests/Messages_unittest.cpp tests/VelocityWatchdog_unittest.cpp
  DEPS marco::rosbridge marco::sim)
