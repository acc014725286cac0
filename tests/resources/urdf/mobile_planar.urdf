<?xml version="1.0"?>
<!-- A mobile base on a planar joint carrying a one-joint arm. -->
<robot name="mobile_planar">
  <link name="world"/>
  <joint name="base_joint" type="planar">
    <parent link="world"/><child link="base"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <link name="base">
    <collision><geometry><box size="0.5 0.4 0.2"/></geometry></collision>
  </link>
  <joint name="arm_joint" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0.2 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <link name="arm">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision>
  </link>
</robot>
