<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 6-DOF anthropomorphic arm made of primitives, for the Cage problem (Sahbani et al., IROS 2002, Fig. 1).
     Shoulder at z = 0.4 m, upper arm 0.5 m, forearm 0.45 m, wrist centre to gripper frame 0.25 m.
     The hand is a palm and two fingers with an 0.08 m gap between their inner faces (open jaws around a
     0.04 m bar); the gripper frame is 0.10 m from the hand flange, between the fingers, z towards the tips. -->
<robot name="cage_arm">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.155"/>
      <geometry><cylinder radius="0.1" length="0.29"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.07" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="0.08 0.08 0.5"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><box size="0.06 0.06 0.4"/></geometry>
    </collision>
  </link>
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.45"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_link">
    <collision>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_link"/>
    <child link="wrist_rod"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_rod">
    <collision>
      <origin xyz="0 0 0.075"/>
      <geometry><cylinder radius="0.025" length="0.13"/></geometry>
    </collision>
  </link>
  <joint name="hand_roll" type="revolute">
    <parent link="wrist_rod"/>
    <child link="hand"/>
    <origin xyz="0 0 0.15"/>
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
