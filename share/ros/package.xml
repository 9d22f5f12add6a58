<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The launch files' package: roslaunch finds marco-sim and marco-ros-bridge through it
     (ROS_PACKAGE_PATH=share, or the installed share/marco). -->
<package format="2">
  <name>marco_ros</name>
  <version>0.1.0</version>
  <description>MARCO Navigator's robots on ROS 1: marco-sim and one marco-ros-bridge per robot</description>
  <maintainer email="marco@localhost">MARCO Navigator</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
</package>
