<!-- robot-bimanual: the simulated bimanual robot of docs/robot-sim.md. Two hands hold a hockey stick at two
     fixture points; the stick's pose follows from the hands (sim::BimanualScene computes it, docs/robot-sim.md
     "Stick"), its blade is a dynamic body servoed along that pose, and it passes a puck across a floor with
     friction. Floor frame: x forward, y to the robot's left, z up, origin on the floor below the torso centre.
     Contact bits (contype = what a geom is, conaffinity = what it hits): 1 floor and boards, 2 blade; the puck is 3,
     so it touches both; the blade never touches the floor; everything else is visual only (0). -->
<mujoco model="robot-bimanual">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81" cone="elliptic"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <!-- Flat, bright light without highlights, so the puck and the targets keep recognisable colours. -->
    <headlight ambient="0.6 0.6 0.6" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <default>
    <geom contype="0" conaffinity="0" friction="0.3 0.005 0.0001" solref="0.004 1"/>
    <joint damping="0" armature="0"/>
  </default>
  <custom>
    <!-- Read by sim::BimanualScene (docs/robot-sim.md "Scene"); lengths in m, angles in rad. -->
    <numeric name="left_shoulder" data="-0.05 0.22 1.2"/>
    <numeric name="right_shoulder" data="-0.05 -0.22 1.2"/>
    <!-- Each arm reaches a hand target between these distances from its shoulder, else "no_ik". -->
    <numeric name="arm_reach" data="0.1 1.05"/>
    <!-- The hands' start positions, x and y; their heights follow from the stick (blade on the floor). -->
    <numeric name="left_hand_start" data="0.21 0.393"/>
    <numeric name="right_hand_start" data="0.21 -0.007"/>
    <!-- Distance between the two fixture points, and from the right fixture along the shaft to the blade. -->
    <numeric name="stick_fixture_distance" data="0.7"/>
    <numeric name="stick_extension" data="0.6"/>
    <!-- The stick cannot be held when the hands' horizontal distance exceeds this share of the fixture
         distance ("constraint"). -->
    <numeric name="stick_max_span" data="0.97"/>
    <!-- Left wrist: the blade face turns about the vertical by wrist_gain * (w - wrist_neutral). -->
    <numeric name="wrist" data="-0.285 0.5"/>
    <!-- Hand speed at s = 1 (m/s) and acceleration (m/s^2) of the trapezoidal profile of the longer move. -->
    <numeric name="hand_speed" data="1.5 8.0"/>
    <!-- Blade servo: natural frequency (rad/s) and damping ratio. -->
    <numeric name="blade_servo" data="60 1"/>
    <!-- Mechanical fuse: a blade-puck contact normal force above this (N) breaks it ("fuse"). -->
    <numeric name="fuse_force" data="150"/>
    <!-- Simulated time after the swing for the puck to come to rest, at most (s), and the rest speed (m/s). -->
    <numeric name="settle" data="6.0 0.002"/>
  </custom>
  <asset>
    <texture name="sky" type="skybox" builtin="flat" rgb1="0.75 0.78 0.82" rgb2="0.75 0.78 0.82" width="32"
             height="32"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="1 0 4" dir="0 0 -1" diffuse="0.35 0.35 0.35" castshadow="false"/>
    <!-- Head camera: 1.65 m up, looking forward and down at 45 degrees; image right = the robot's right (-y). It
         sees the whole rink, from just behind the blade to the far boards. -->
    <camera name="head" pos="-0.05 0 1.65" xyaxes="0 -1 0 0.70710678 0 0.70710678" fovy="75"/>
    <!-- Hardwood floor: its sliding friction (the puck's own is lower, and MuJoCo takes the larger) sets how far
         the puck slides. -->
    <geom name="floor" type="plane" pos="3 0 0" size="8 6 0.05" rgba="0.62 0.47 0.33 1" contype="1" conaffinity="1"
          friction="0.12 0.005 0.0001" condim="3"/>
    <!-- Boards around the rink, along the head camera's field of view, keep every pass in sight (only the puck touches
         them). The side boards run from (-0.45, +-0.79) to (4.8, +-4.1); the far board is at x = 4.8. -->
    <geom name="board_far" type="box" pos="4.83 0 0.05" size="0.03 4.1 0.05" rgba="0.92 0.92 0.9 1" contype="1"
          conaffinity="1"/>
    <geom name="board_back" type="box" pos="-0.48 0 0.05" size="0.03 0.8 0.05" rgba="0.92 0.92 0.9 1" contype="1"
          conaffinity="1"/>
    <geom name="board_left" type="box" pos="2.175 2.47 0.05" size="3.105 0.03 0.05" euler="0 0 0.5625"
          rgba="0.92 0.92 0.9 1" contype="1" conaffinity="1"/>
    <geom name="board_right" type="box" pos="2.175 -2.47 0.05" size="3.105 0.03 0.05" euler="0 0 -0.5625"
          rgba="0.92 0.92 0.9 1" contype="1" conaffinity="1"/>
    <!-- The robot's body, visual only. -->
    <geom name="pedestal" type="cylinder" pos="-0.12 0 0.35" size="0.16 0.35" rgba="0.25 0.25 0.27 1"/>
    <geom name="torso" type="box" pos="-0.1 0 0.95" size="0.12 0.2 0.25" rgba="0.55 0.12 0.10 1"/>
    <geom name="head" type="box" pos="-0.13 0 1.6" size="0.06 0.13 0.09" rgba="0.2 0.2 0.22 1"/>
    <geom name="left_shoulder" type="sphere" pos="-0.05 0.22 1.2" size="0.07" rgba="0.55 0.12 0.10 1"/>
    <geom name="right_shoulder" type="sphere" pos="-0.05 -0.22 1.2" size="0.07" rgba="0.55 0.12 0.10 1"/>
    <!-- Forearms, hands and stick shaft: mocap bodies posed from the stick (visual only). A forearm runs from its
         hand towards its shoulder; the upper arms are not drawn, so they never hide the floor from the head camera. -->
    <body name="left_arm" mocap="true" pos="0 0 -2">
      <geom name="left_arm" type="capsule" size="0.03 0.12" rgba="0.6 0.6 0.62 1"/>
    </body>
    <body name="right_arm" mocap="true" pos="0 0 -2">
      <geom name="right_arm" type="capsule" size="0.03 0.12" rgba="0.6 0.6 0.62 1"/>
    </body>
    <body name="left_hand" mocap="true" pos="0 0 -2">
      <geom name="left_hand" type="sphere" size="0.04" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="right_hand" mocap="true" pos="0 0 -2">
      <geom name="right_hand" type="sphere" size="0.04" rgba="0.3 0.3 0.32 1"/>
    </body>
    <body name="stick" mocap="true" pos="0 0 -2">
      <!-- Half-length 0.65 = (fixture distance + extension) / 2; the shaft runs along the body's z. -->
      <geom name="shaft" type="capsule" size="0.014 0.65" rgba="0.85 0.75 0.45 1"/>
    </body>
    <!-- The blade: centre at the stick's lower end (x, y, z = 0.035), face normal +x at the start. It moves in the
         floor plane and turns about the vertical, servoed along the pose the hands give it. Effective mass of the
         stick and arms at the blade: 1.5 kg. -->
    <body name="blade" pos="0.21 -0.35 0.035">
      <joint name="blade_x" type="slide" axis="1 0 0"/>
      <joint name="blade_y" type="slide" axis="0 1 0"/>
      <joint name="blade_yaw" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="1.5" diaginertia="0.012 0.012 0.012"/>
      <geom name="blade" type="box" size="0.012 0.15 0.03" rgba="0.12 0.12 0.12 1" contype="2" conaffinity="2"
            condim="3"/>
    </body>
    <!-- The puck: 170 g, radius 3.8 cm, 2 cm high, blue (RGB 20 60 200). It slides and turns on the floor and may
         be lifted off it, but never tips over (no roll or pitch freedom). -->
    <body name="puck" pos="0.45 -0.35 0.01">
      <joint name="puck_x" type="slide" axis="1 0 0" damping="0.001"/>
      <joint name="puck_y" type="slide" axis="0 1 0" damping="0.001"/>
      <joint name="puck_z" type="slide" axis="0 0 1"/>
      <joint name="puck_yaw" type="hinge" axis="0 0 1" damping="0.0001"/>
      <geom name="puck" type="cylinder" size="0.038 0.01" mass="0.17" rgba="0.078 0.235 0.784 1" contype="3"
            conaffinity="3" condim="3" friction="0.01 0.005 0.0001"/>
    </body>
    <!-- Green target disc (visual only), hidden below the floor until a target is shown. -->
    <body name="target" mocap="true" pos="0 0 -1">
      <geom name="target_marker" type="cylinder" size="0.06 0.001" rgba="0.10 0.80 0.15 1"/>
    </body>
  </worldbody>
  <actuator>
    <!-- Forces computed by the blade servo (BimanualScene): N on the slides, N m on the hinge. -->
    <motor name="blade_x" joint="blade_x"/>
    <motor name="blade_y" joint="blade_y"/>
    <motor name="blade_yaw" joint="blade_yaw"/>
  </actuator>
</mujoco>
