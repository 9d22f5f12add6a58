<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause
     Robot `id`'s bridge under robot<id> (marco-sim's robot on port + id), then, down to robot0,
     the others' (roslaunch has no loop: the file includes itself). -->
<launch>
  <arg name="id"/>
  <arg name="port"/>
  <arg name="map"/>
  <arg name="robot_port" value="$(eval int(arg('port')) + int(arg('id')))"/>
  <group ns="robot$(arg id)">
    <node pkg="marco_ros" type="marco-ros-bridge" name="bridge" output="log" respawn="true"
          respawn_delay="2" args="--robot tcp://127.0.0.1:$(arg robot_port) --map $(arg map)"/>
  </group>
  <include if="$(eval int(arg('id')) > 0)" file="$(dirname)/robot.launch">
    <arg name="id" value="$(eval int(arg('id')) - 1)"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="map" value="$(arg map)"/>
  </include>
</launch>
