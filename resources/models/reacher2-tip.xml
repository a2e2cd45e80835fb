<!-- reacher2-tip: 2-link ReacherOneShot striker, basic puck, only the fingertip collides (the reference's contact bits) (docs/environments.md). -->
<mujoco model="reacher2-tip">
  <include file="reacher_parts/arena.xml"/>
  <include file="reacher_parts/contact_fingertip.xml"/>
  <include file="reacher_parts/arm2.xml"/>
  <include file="reacher_parts/puck_basic.xml"/>
</mujoco>
