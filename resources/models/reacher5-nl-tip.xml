<!-- reacher5-nl-tip: 5-link ReacherOneShot striker, "no limits" puck, only the fingertip collides (the reference's contact bits) (docs/environments.md). -->
<mujoco model="reacher5-nl-tip">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_fingertip.xml"/>
  <include file="reacher_parts/arm5.xml"/>
  <include file="reacher_parts/puck_no_limits.xml"/>
</mujoco>
