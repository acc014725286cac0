<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A holonomic mobile manipulator made of primitives for the MobM problem (Sahbani et al., IROS 2002, Fig. 8):
     base x, y (prismatic) and yaw (revolute), then a 6-DOF arm on the base (9 DOF in all).
     Base 0.5 x 0.4 m, top at 0.22 m; shoulder at 0.33 m; upper arm 0.40 m, forearm 0.35 m, wrist centre to
     gripper frame 0.22 m. Folded (shoulder 0, elbow pi/2, wrist pi/2) the robot is 0.77 m tall. The hand is the
     Cage arm's: fingers 0.08 m apart inside, gripper frame 0.10 m from the hand flange. -->
<robot name="mobm_robot">
  <link name="world_link"/>
  <joint name="base_x" type="prismatic">
    <parent link="world_link"/>
    <child link="base_x_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.5" upper="3.5" effort="100" velocity="1"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/>
    <child link="base_y_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="2.2" effort="100" velocity="1"/>
  </joint>
  <link name="base_y_link"/>
  <joint name="base_yaw" type="revolute">
    <parent link="base_y_link"/>
    <child link="base_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="100" velocity="1"/>
  </joint>
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.12"/>
      <geometry><box size="0.5 0.4 0.2"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0.1 0 0.22"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.11"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><box size="0.07 0.07 0.4"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 0.15"/>
      <geometry><box size="0.06 0.06 0.3"/></geometry>
    </collision>
  </link>
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.35"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_link">
    <collision>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_link"/>
    <child link="wrist_rod"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_rod">
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="hand_roll" type="revolute">
    <parent link="wrist_rod"/>
    <child link="hand"/>
    <origin xyz="0 0 0.12"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="50" velocity="3"/>
  </joint>
  <link name="hand">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.04 0.14 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0475 0.0775"/>
      <geometry><box size="0.03 0.015 0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0475 0.0775"/>
      <geometry><box size="0.03 0.015 0.075"/></geometry>
    </collision>
  </link>
</robot>
