<!-- Basic puck (SPEC 4.1): sphere r 0.025 (mass 0.065 kg) on x/y slides with armature 1 (effective mass
     ~1.07 kg), damping 0.1, range +-0.3 m; it does not touch the floor, so it is still sliding at 2 s.
     100 control steps of 2 physics steps = 2 s. -->
<mujoco>
  <custom>
    <numeric name="control_steps" data="100"/>
    <numeric name="frame_skip" data="2"/>
  </custom>
  <worldbody>
    <body name="puck" pos="0 0 0.01">
      <joint name="puck_x" type="slide" axis="1 0 0" limited="true" range="-0.3 0.3" damping="0.1"/>
      <joint name="puck_y" type="slide" axis="0 1 0" limited="true" range="-0.3 0.3" damping="0.1"/>
      <geom name="puck" type="sphere" size="0.025" contype="2" conaffinity="0" rgba="0.10 0.25 0.90 1"/>
    </body>
  </worldbody>
</mujoco>
