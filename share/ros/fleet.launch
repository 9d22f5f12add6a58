<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause
     A fleet on one ROS graph: marco-sim serving `robots` simulated Pioneers on the office (on
     127.0.0.1:port, port+1, ...), and one marco-ros-bridge per robot under robot0 ... robotN-1,
     each with the map. roslaunch starts a master when there is none at ROS_MASTER_URI.
       ROS_PACKAGE_PATH=share roslaunch marco_ros fleet.launch robots:=4 (or roslaunch share/ros/fleet.launch)
     then: rviz -d share/ros/marco.rviz -->
<launch>
  <arg name="robots" default="2"/>
  <arg name="port" default="8101"/>
  <arg name="map" default="$(dirname)/../../maps/office/office.map"/>
  <arg name="seed" default="1"/>
  <node pkg="marco_ros" type="marco-sim" name="marco_sim" required="true" output="log"
        args="--map $(arg map) --robots $(arg robots) --port $(arg port) --seed $(arg seed)"/>
  <include file="$(dirname)/robot.launch">
    <arg name="id" value="$(eval int(arg('robots')) - 1)"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="map" value="$(arg map)"/>
  </include>
</launch>
