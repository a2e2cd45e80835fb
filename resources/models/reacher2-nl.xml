<!-- reacher2-nl: 2-link ReacherOneShot striker, "no limits" puck, every link collides with the walls (docs/environments.md). -->
<mujoco model="reacher2-nl">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_whole_arm.xml"/>
  <include file="reacher_parts/arm2.xml"/>
  <include file="reacher_parts/puck_no_limits.xml"/>
</mujoco>
