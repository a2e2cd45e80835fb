<!-- "No limits" puck (SPEC 4.1, the reference's transfer variant): cylinder r 0.025, half-height 0.01, resting
     on the floor (it collides with it), friction 3, slide damping 1, no slide range; 500 control steps. -->
<mujoco>
  <custom>
    <numeric name="control_steps" data="500"/>
    <numeric name="frame_skip" data="2"/>
  </custom>
  <worldbody>
    <body name="puck" pos="0 0 0.01">
      <joint name="puck_x" type="slide" axis="1 0 0" limited="false" damping="1"/>
      <joint name="puck_y" type="slide" axis="0 1 0" limited="false" damping="1"/>
      <geom name="puck" type="cylinder" size="0.025 0.01" friction="3 0.005 0.0001" contype="2" conaffinity="4"
            rgba="0.10 0.25 0.90 1"/>
    </body>
  </worldbody>
</mujoco>
