<!-- Smoke-test scene: a ball in free fall (no contacts) and a green box seen by a top-down camera. -->
<mujoco model="smoke">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.7 0.7 0.7" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1" rgba="0.5 0.5 0.5 1"/>
    <camera name="top" pos="0 0 2" xyaxes="1 0 0 0 1 0" fovy="45"/>
    <geom name="marker" type="box" pos="0.3 0.2 0.05" size="0.05 0.05 0.05" rgba="0 1 0 1"/>
    <body name="ball" pos="-0.3 0 1">
      <freejoint/>
      <geom type="sphere" size="0.05" rgba="1 0 0 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
