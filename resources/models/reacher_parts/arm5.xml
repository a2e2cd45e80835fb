<!-- 5-link arm (SPEC 4.1): base at (0, -0.22), links of 0.07 m along the body's +y axis at q = 0, fingertip
     sphere r 0.01 0.08 m past the last joint. -->
<mujoco>
  <custom>
    <numeric name="start_pose" data="-1.2 2.5 0 -2.5 1.2"/>
    <numeric name="param_lo" data="-1.57 -3.14 -3.14 -3.14 -3.14"/>
    <numeric name="param_hi" data="1.57 3.14 3.14 3.14 3.14"/>
    <numeric name="param_count" data="7 7 7 7 7"/>
  </custom>
  <worldbody>
    <body name="link0" pos="0 -0.22 0.01">
      <joint name="joint0" type="hinge" axis="0 0 1" limited="true" range="-1.5708 1.5708"/>
      <geom name="link0" class="link" type="capsule" fromto="0 0 0 0 0.07 0" size="0.008"/>
      <body name="link1" pos="0 0.07 0">
        <joint name="joint1" type="hinge" axis="0 0 1" limited="true" range="-3.1416 3.1416"/>
        <geom name="link1" class="link" type="capsule" fromto="0 0 0 0 0.07 0" size="0.008"/>
        <body name="link2" pos="0 0.07 0">
          <joint name="joint2" type="hinge" axis="0 0 1" limited="true" range="-3.1416 3.1416"/>
          <geom name="link2" class="link" type="capsule" fromto="0 0 0 0 0.07 0" size="0.008"/>
          <body name="link3" pos="0 0.07 0">
            <joint name="joint3" type="hinge" axis="0 0 1" limited="true" range="-3.1416 3.1416"/>
            <geom name="link3" class="link" type="capsule" fromto="0 0 0 0 0.07 0" size="0.008"/>
            <body name="link4" pos="0 0.07 0">
              <joint name="joint4" type="hinge" axis="0 0 1" limited="true" range="-3.1416 3.1416"/>
              <geom name="link4" class="link" type="capsule" fromto="0 0 0 0 0.07 0" size="0.008"/>
              <body name="fingertip" pos="0 0.08 0">
                <geom name="fingertip" class="tip" type="sphere" size="0.01"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Stiffness gear^2 * kp = 100 N m/rad, as for the 2-link arm. -->
  <actuator>
    <position name="servo0" joint="joint0" gear="10" kp="1"/>
    <position name="servo1" joint="joint1" gear="10" kp="1"/>
    <position name="servo2" joint="joint2" gear="10" kp="1"/>
    <position name="servo3" joint="joint3" gear="10" kp="1"/>
    <position name="servo4" joint="joint4" gear="10" kp="1"/>
  </actuator>
</mujoco>
