<?xml version="1.0"?>
<!-- A rigid object: a box with a mesh handle on a fixed joint; mesh relative to this file. -->
<robot name="mug">
  <link name="body">
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.04" length="0.1"/></geometry></collision>
  </link>
  <joint name="handle_joint" type="fixed">
    <parent link="body"/><child link="handle"/><origin xyz="0.05 0 0.05" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="handle">
    <visual><geometry><mesh filename="does_not_matter.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><mesh filename="../meshes/tetra_ascii.stl" scale="0.01 0.01 0.01"/></geometry></collision>
  </link>
</robot>
