<?xml version="1.0"?>
<robot name="floating_body">
  <link name="world"/>
  <joint name="free" type="floating">
    <parent link="world"/><child link="body"/><origin xyz="1 2 3"/>
  </joint>
  <link name="body">
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
</robot>
