<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Test robot of the path validator tests: a 4-DOF gantry (prismatic x, y, z + revolute yaw), primitives only.
     Gripper frame = link "tool" (z up, origin between the fingers), so the gripper pose is the closed form
     Trans(x, y, z) * Rz(yaw): configurations that hold the object are computed exactly, without IK.
     Only "tool" has geometry: a palm 0.04..0.06 m above the gripper origin and two fingers at y = +-0.04
     (inner faces 0.035 from the origin), reaching 0.015 below it. -->
<robot name="validator_gantry">
  <link name="base"/>
  <joint name="x" type="prismatic">
    <parent link="base"/>
    <child link="carriage_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="1"/>
  </joint>
  <link name="carriage_x"/>
  <joint name="y" type="prismatic">
    <parent link="carriage_x"/>
    <child link="carriage_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="1"/>
  </joint>
  <link name="carriage_y"/>
  <joint name="z" type="prismatic">
    <parent link="carriage_y"/>
    <child link="carriage_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.6" effort="100" velocity="1"/>
  </joint>
  <link name="carriage_z"/>
  <joint name="yaw" type="revolute">
    <parent link="carriage_z"/>
    <child link="tool"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.2" upper="3.2" effort="10" velocity="1"/>
  </joint>
  <link name="tool">
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.055"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.055"/></geometry>
    </collision>
  </link>
</robot>
