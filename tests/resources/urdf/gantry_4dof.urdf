<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 4-DOF gantry (prismatic x, y, z + revolute yaw) with a small two-finger gripper, primitives only.
     Gripper frame: link "tool", z pointing down (towards the table) at the fingertips. -->
<robot name="gantry_4dof">
  <link name="frame">
    <collision>
      <origin xyz="0 0 1.5" rpy="0 0 0"/>
      <geometry><box size="2.4 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gantry_x" type="prismatic">
    <parent link="frame"/>
    <child link="carriage_x"/>
    <origin xyz="0 0 1.5" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="1"/>
  </joint>
  <link name="carriage_x">
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 2.0 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gantry_y" type="prismatic">
    <parent link="carriage_x"/>
    <child link="carriage_y"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="0.9" effort="100" velocity="1"/>
  </joint>
  <link name="carriage_y">
    <collision>
      <geometry><box size="0.12 0.12 0.06"/></geometry>
    </collision>
  </link>
  <joint name="gantry_z" type="prismatic">
    <parent link="carriage_y"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="1.0" effort="100" velocity="1"/>
  </joint>
  <link name="column">
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="gantry_yaw" type="revolute">
    <parent link="column"/>
    <child link="hand"/>
    <origin xyz="0 0 -0.4" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10" velocity="1"/>
  </joint>
  <link name="hand">
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.04 0.12 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_finger_joint" type="fixed">
    <parent link="hand"/>
    <child link="left_finger"/>
    <origin xyz="0 0.05 0.07" rpy="0 0 0"/>
  </joint>
  <link name="left_finger">
    <collision><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="right_finger_joint" type="fixed">
    <parent link="hand"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.05 0.07" rpy="0 0 0"/>
  </joint>
  <link name="right_finger">
    <collision><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
