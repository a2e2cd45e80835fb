<!-- Shared arena of the ReacherOneShot strikers (SPEC 4.1): integrator, floor, U-shaped walls, top camera,
     target marker. Included by every resources/models/reacher*.xml; not a model on its own.
     Contact bits (contype = what a geom is, conaffinity = what it hits):
       1 arm (links, fingertip)   2 puck   4 floor   8 walls -->
<mujoco>
  <compiler angle="radian" inertiafromgeom="true"/>
  <!-- SPEC: RK4, dt = 0.01 s. Gravity only matters where a puck touches the floor (the -nl variants). -->
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81"/>
  <visual>
    <!-- Default offscreen buffer; the renderer enlarges it on its own copy of the model. -->
    <global offwidth="640" offheight="480"/>
    <!-- Flat, bright lighting without specular highlights, so colours stay recognisable in tests. -->
    <headlight ambient="0.65 0.65 0.65" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <default>
    <!-- SPEC: every joint has armature 1 and damping 1 (the puck slides override damping). -->
    <joint armature="1" damping="1"/>
    <geom density="1000" friction="1 0.005 0.0001"/>
  </default>
  <worldbody>
    <!-- Top-down camera: image right = +x, image up = +y; sees x in [-0.5, 0.5], y in [-0.3, 0.45] at 4:3. -->
    <camera name="top" pos="0 0.075 0.9153" xyaxes="1 0 0 0 1 0" fovy="45"/>
    <geom name="floor" type="plane" size="0.7 0.7 0.05" rgba="0.86 0.86 0.82 1" contype="4" conaffinity="0"/>
    <geom name="wall_back" type="capsule" fromto="-0.16 -0.25 0.01 0.16 -0.25 0.01" size="0.02"
          contype="8" conaffinity="0" rgba="0.45 0.30 0.18 1"/>
    <geom name="wall_left" type="capsule" fromto="-0.16 -0.25 0.01 -0.16 0 0.01" size="0.02"
          contype="8" conaffinity="0" rgba="0.45 0.30 0.18 1"/>
    <geom name="wall_right" type="capsule" fromto="0.16 -0.25 0.01 0.16 0 0.01" size="0.02"
          contype="8" conaffinity="0" rgba="0.45 0.30 0.18 1"/>
    <!-- Visual-only target marker: a mocap body (no degrees of freedom) whose geom collides with nothing.
         It waits below the floor (hidden) until a trial is given a target. -->
    <body name="target" mocap="true" pos="0 0 -1">
      <geom name="target_marker" type="cylinder" size="0.02 0.001" contype="0" conaffinity="0" mass="0.001"
            rgba="0.10 0.80 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
