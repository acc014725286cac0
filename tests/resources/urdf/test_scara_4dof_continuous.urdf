<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- test_scara_4dof.urdf with its shoulder and wrist joints continuous (no limits): the robot of
     tests/resources/problems/pick_place_continuous.yaml, whose start turns the wrist 2 rad, so that sub-queries start
     and end beyond the [-pi, pi] in which the sub-query planner samples a continuous joint. See test_scara_4dof.urdf
     for the geometry. -->
<robot name="test_scara_4dof_continuous">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.40"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.06 0.04"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.35 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="wrist_slide" type="prismatic">
    <parent link="forearm"/>
    <child link="quill"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.30" effort="10" velocity="0.5"/>
  </joint>
  <link name="quill">
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="quill"/>
    <child link="gripper"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="2"/>
  </joint>
  <link name="gripper">
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.04 0.13 0.02"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="gripper"/>
    <child link="finger_left"/>
    <origin xyz="0 0.05 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.015" upper="0.01" effort="10" velocity="0.1"/>
  </joint>
  <link name="finger_left">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.01 0.06"/></geometry>
    </collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.05 -0.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.015" upper="0.01" effort="10" velocity="0.1"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_right">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.01 0.06"/></geometry>
    </collision>
  </link>
</robot>
