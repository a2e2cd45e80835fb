<!-- Contact model "fingertip only" (the reference implementation's contact bits): only the fingertip sphere
     collides, with the puck and with the walls; the links pass through both. -->
<mujoco>
  <default>
    <default class="link"><geom contype="0" conaffinity="0" rgba="0.90 0.55 0.15 0.6"/></default>
    <default class="tip"><geom contype="1" conaffinity="10" rgba="0.75 0.15 0.15 1"/></default>
  </default>
</mujoco>
