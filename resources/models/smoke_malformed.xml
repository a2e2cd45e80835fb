<!-- Deliberately malformed: a geom with an unknown type. Used to check that MuJoCo errors become exceptions. -->
<mujoco model="malformed">
  <worldbody>
    <geom type="dodecahedron" size="0.1"/>
  </worldbody>
</mujoco>
