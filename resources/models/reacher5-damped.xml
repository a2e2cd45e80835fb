<!-- reacher5-damped: 5-link ReacherOneShot striker, damped puck, every link collides with the walls (docs/environments.md). -->
<mujoco model="reacher5-damped">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_whole_arm.xml"/>
  <include file="reacher_parts/arm5.xml"/>
  <include file="reacher_parts/puck_damped.xml"/>
</mujoco>
