<!-- Contact model "whole arm" (the default, the physical reading of the paper): every link and the fingertip
     collide with the walls (a failed trial) and with the puck. -->
<mujoco>
  <default>
    <default class="link"><geom contype="1" conaffinity="10" rgba="0.90 0.55 0.15 1"/></default>
    <default class="tip"><geom contype="1" conaffinity="10" rgba="0.75 0.15 0.15 1"/></default>
  </default>
</mujoco>
