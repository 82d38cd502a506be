<?xml version="1.0"?>
<!-- ROS package manifest for lion_node. CMake copies it to <build>/ros/lion/ next to a link
     to the built binary, so `ROS_PACKAGE_PATH=<build>/ros roslaunch launch/lion.launch`
     finds pkg="lion" type="lion_node" without a catkin workspace. -->
<package format="2">
  <name>lion</name>
  <version>0.1.0</version>
  <description>LION lidar-inertial odometry as a ROS1 node (lion_node)</description>
  <maintainer email="lion-cpp@users.noreply.invalid">LION-C++</maintainer>
  <license>BSD-3-Clause</license>
</package>
