<?xml version="1.0"?>
<!-- LION as a ROS1 node: see docs/modules/apps.md for the commands (roscore,
     roslaunch of this file with config:=FILE, rosbag play with the clock option). The
     node is found as pkg "lion" through ROS_PACKAGE_PATH=<build>/ros (made by CMake).
     (XML comments cannot hold two dashes, so the full command lines are in docs/modules/apps.md.) -->
<launch>
  <arg name="config" default="" doc="YAML config, the file `lion run --config` takes (empty: built-in defaults)"/>
  <arg name="method" default="lion" doc="lion | scan-to-scan | hero (LION and WIO under the supervisor)"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link" doc="frame of the IMU body B: the published pose is T_odom_B"/>
  <arg name="publish_tf" default="true"/>
  <arg name="reorder_window" default="0.1" doc="[s] messages are held this long (stamp time) to sort them"/>
  <arg name="max_queued_scans" default="5" doc="lidar scans waiting for the estimator beyond this are dropped (oldest first)"/>
  <arg name="use_sim_time" default="true" doc="true when playing a bag with rosbag play --clock"/>
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <node name="lion_node" pkg="lion" type="lion_node" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="method" value="$(arg method)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <param name="reorder_window" value="$(arg reorder_window)"/>
    <param name="max_queued_scans" value="$(arg max_queued_scans)"/>
    <!-- Topics come from the config (imu.topic, lidar.topic, wheel.topic); override here:
    <param name="imu_topic" value="/imu/data"/>
    <param name="lidar_topic" value="/velodyne_points"/>
    <param name="wheel_topic" value="/wheel/odom"/>
         Any config key can be overridden the same way, as section/key:
    <param name="gicp/max_iterations" value="20"/>
    -->
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/../config/rviz/lion.rviz"/>
</launch>
