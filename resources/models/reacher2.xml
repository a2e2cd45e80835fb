<!-- reacher2: 2-link ReacherOneShot striker, basic puck, every link collides with the walls (docs/environments.md). -->
<mujoco model="reacher2">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_whole_arm.xml"/>
  <include file="reacher_parts/arm2.xml"/>
  <include file="reacher_parts/puck_basic.xml"/>
</mujoco>
