<!-- infosearch-ros-bridge for a robot on this ROS graph (docs/ros.md "Launch file"). Remap the bridge's topics to
     your robot's, and set the robot's limits: the studio's learner never asks for a swing outside them.
       export ROS_PACKAGE_PATH=$PWD/hardware/ros INFOSEARCH_ROS_BRIDGE=$PWD/build/hardware/ros/infosearch-ros-bridge
       roslaunch hardware/ros/launch/infosearch_bridge.launch port:=5555
     Add fake_robot:=true to try it without a robot (hardware/ros/fake_robot.py). -->
<launch>
  <arg name="port" default="5555"/>
  <arg name="host" default="127.0.0.1"/>
  <arg name="log" default="infosearch-ros-bridge-audit.jsonl"/>
  <arg name="fake_robot" default="false"/>
  <arg name="hang_at" default="0"/>
  <arg name="fake_robot_log" default=""/>

  <node name="infosearch_ros_bridge" pkg="infosearch_ros" type="bridge_node" args="--host $(arg host) --port $(arg port) --log $(arg log)"
        output="screen" required="true">
    <!-- The bridge's topics (left) onto the robot's (right). -->
    <remap from="swing" to="/robot/swing_command"/>
    <remap from="reset" to="/robot/reset_command"/>
    <remap from="result" to="/robot/command_result"/>
    <remap from="estop" to="/robot/estop"/>
    <remap from="image" to="/camera/image_raw"/>
    <remap from="left_hand" to="/robot/left_hand"/>
    <remap from="right_hand" to="/robot/right_hand"/>
    <remap from="joint_states" to="/robot/joint_states"/>
    <!-- The protocol's hello limits (docs/robot-protocol.md "Messages"): those of the simulated robot. -->
    <rosparam>
      robot: infosearch-ros-bridge
      parameters: [l_x, l_y, r_x, r_y, w, s]
      limits:
        parameters:
          l_x: [-0.5, 0.3]
          l_y: [-0.3, 0.3]
          r_x: [-0.2, 0.4]
          r_y: [-0.3, 0.7]
          w: [-1.2, 0.6]
          s: [0.25, 1.0]
        max_swing_s: 10.0
        workspace:
          left: {x: [-0.3, 1.0], y: [-0.4, 1.2], z: [0.0, 2.0]}
          right: {x: [-0.3, 1.0], y: [-1.0, 0.6], z: [0.0, 2.0]}
      timeouts: {reset_ms: 4000, frame_ms: 2000, connect_ms: 3000}
    </rosparam>
  </node>

  <node if="$(arg fake_robot)" name="infosearch_fake_robot" pkg="infosearch_ros" type="fake_robot.py"
        output="screen">
    <remap from="swing" to="/robot/swing_command"/>
    <remap from="reset" to="/robot/reset_command"/>
    <remap from="result" to="/robot/command_result"/>
    <remap from="estop" to="/robot/estop"/>
    <remap from="image" to="/camera/image_raw"/>
    <remap from="left_hand" to="/robot/left_hand"/>
    <remap from="right_hand" to="/robot/right_hand"/>
    <param name="hang_at" value="$(arg hang_at)"/>
    <param name="log" value="$(arg fake_robot_log)"/>
  </node>
</launch>
