<?xml version="1.0"?>
<!-- Makes hardware/ros a ROS package for roslaunch (docs/ros.md "Launch file"): with this folder on
     ROS_PACKAGE_PATH, launch/infosearch_bridge.launch finds its nodes. Nothing here is built by catkin. -->
<package format="2">
  <name>infosearch_ros</name>
  <version>1.0.0</version>
  <description>Informed Search Studio's ROS 1 bridge (infosearch-ros-bridge) and a fake robot for trying it.</description>
  <maintainer email="none@localhost">Informed Search Studio</maintainer>
  <license>GPL-3.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rospy</exec_depend>
</package>
