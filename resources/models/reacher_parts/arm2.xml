<!-- 2-link arm (SPEC 4.1): base at (0, -0.22), links of 0.15 m along the body's +y axis at q = 0 (so the
     angle zero of the arm is the outcome frame's zero axis), fingertip sphere r 0.01 just past link 1. -->
<mujoco>
  <custom>
    <numeric name="start_pose" data="-1 2"/>
    <numeric name="param_lo" data="-1.57 -3.14"/>
    <numeric name="param_hi" data="1.57 3.14"/>
    <numeric name="param_count" data="150 150"/>
  </custom>
  <worldbody>
    <body name="link0" pos="0 -0.22 0.01">
      <joint name="joint0" type="hinge" axis="0 0 1" limited="true" range="-1.5708 1.5708"/>
      <!-- Radius 0.008 leaves 2 mm between the base and the back wall (surface at y = -0.23). -->
      <geom name="link0" class="link" type="capsule" fromto="0 0 0 0 0.15 0" size="0.008"/>
      <body name="link1" pos="0 0.15 0">
        <joint name="joint1" type="hinge" axis="0 0 1" limited="true" range="-3.1416 3.1416"/>
        <geom name="link1" class="link" type="capsule" fromto="0 0 0 0 0.15 0" size="0.008"/>
        <body name="fingertip" pos="0 0.16 0">
          <geom name="fingertip" class="tip" type="sphere" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Position servos, gear 10, kp 1: torque = gear * kp * (ctrl - gear * q), and ctrl = gear * target, so
       the joint stiffness is gear^2 * kp = 100 N m/rad (SPEC). -->
  <actuator>
    <position name="servo0" joint="joint0" gear="10" kp="1"/>
    <position name="servo1" joint="joint1" gear="10" kp="1"/>
  </actuator>
</mujoco>
