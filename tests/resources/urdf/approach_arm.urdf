<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 6-DOF anthropomorphic arm made of primitives (the kinematics of arm_6dof_primitives.urdf, a slimmer wrist)
     with a parallel-jaw hand for the approach tests: link "hand" (z along the approach direction, y the closing
     direction) holds a palm (x 0.04, y 0.12, z 0.02 m) and two fingers 0.06 m long, 0.08 m apart inside
     (y = +-0.045), 0.02 m wide (x). The grasp frame between the fingers is hand * (0 0 0.07): the finger tips
     reach 0.01 m past it. Reach about 0.85 m from the shoulder (z = 0.3 m). -->
<robot name="approach_arm">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="100" velocity="2"/>
  </joint>
  <link name="link_1">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0.1 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="2"/>
  </joint>
  <link name="link_2">
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.4"/></geometry>
    </collision>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 -0.08 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2"/>
  </joint>
  <link name="link_3">
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="3"/>
  </joint>
  <link name="link_4">
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="3"/>
  </joint>
  <link name="link_5">
    <collision>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="20" velocity="3"/>
  </joint>
  <link name="link_6">
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="link_6"/>
    <child link="hand"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.04 0.12 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.045 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.045 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
  </link>
</robot>
