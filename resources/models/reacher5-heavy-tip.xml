<!-- reacher5-heavy-tip: 5-link ReacherOneShot striker, heavy puck, only the fingertip collides (the reference's contact bits) (docs/environments.md). -->
<mujoco model="reacher5-heavy-tip">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_fingertip.xml"/>
  <include file="reacher_parts/arm5.xml"/>
  <include file="reacher_parts/puck_heavy.xml"/>
</mujoco>
