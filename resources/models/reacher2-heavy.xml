<!-- reacher2-heavy: 2-link ReacherOneShot striker, heavy puck, every link collides with the walls (docs/environments.md). -->
<mujoco model="reacher2-heavy">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_whole_arm.xml"/>
  <include file="reacher_parts/arm2.xml"/>
  <include file="reacher_parts/puck_heavy.xml"/>
</mujoco>
