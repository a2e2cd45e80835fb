<!-- Damped puck (a transfer variant): as the basic puck, but slide damping 1.0 instead of 0.1 (as the "no limits" puck, without its friction), so it
     slows down ten times faster. -->
<mujoco>
  <custom>
    <numeric name="control_steps" data="100"/>
    <numeric name="frame_skip" data="2"/>
  </custom>
  <worldbody>
    <body name="puck" pos="0 0 0.01">
      <joint name="puck_x" type="slide" axis="1 0 0" limited="true" range="-0.3 0.3" damping="1.0"/>
      <joint name="puck_y" type="slide" axis="0 1 0" limited="true" range="-0.3 0.3" damping="1.0"/>
      <geom name="puck" type="sphere" size="0.025" contype="2" conaffinity="0" rgba="0.10 0.25 0.90 1"/>
    </body>
  </worldbody>
</mujoco>
