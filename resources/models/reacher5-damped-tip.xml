<!-- reacher5-damped-tip: 5-link ReacherOneShot striker, damped puck, only the fingertip collides (the reference's contact bits) (docs/environments.md). -->
<mujoco model="reacher5-damped-tip">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_fingertip.xml"/>
  <include file="reacher_parts/arm5.xml"/>
  <include file="reacher_parts/puck_damped.xml"/>
</mujoco>
