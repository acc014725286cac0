<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 4-DOF SCARA made of primitives whose hand holds objects from the side: shoulder and elbow about z (arms of
     0.35 and 0.30 m at z = 0.6 m), a quill sliding down by up to 0.4 m, a wrist about z. The hand hangs 0.15 m
     below the wrist and ends in two horizontal fingers pointing along the hand's x axis, from 0.07 to 0.16 m out,
     0.08 m apart inside. Like many vendor models it carries a "safety_zone" volume (a cylinder of radius 0.5 m
     around the column) that is not a body: problems ignore its collision geometry. -->
<robot name="scara_side_hand">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.6"/></geometry>
    </collision>
  </link>
  <joint name="safety_zone_joint" type="fixed">
    <parent link="base_link"/>
    <child link="safety_zone"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
  </joint>
  <link name="safety_zone">
    <collision>
      <geometry><cylinder radius="0.5" length="1.2"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.175 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.43 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.35 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.15 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.38 0.07 0.05"/></geometry>
    </collision>
  </link>
  <joint name="quill_slide" type="prismatic">
    <parent link="forearm"/>
    <child link="quill"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.45" effort="10" velocity="0.5"/>
  </joint>
  <link name="quill">
    <collision>
      <origin xyz="0 0 0.235" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.47"/></geometry>
    </collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="quill"/>
    <child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="10" velocity="2"/>
  </joint>
  <link name="hand">
    <collision>  <!-- the bar down from the wrist -->
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.13"/></geometry>
    </collision>
    <collision>  <!-- the palm -->
      <origin xyz="0.04 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.06 0.10 0.05"/></geometry>
    </collision>
    <collision>  <!-- fingers, from x = 0.07 to 0.16 -->
      <origin xyz="0.115 0.045 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.09 0.01 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.115 -0.045 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.09 0.01 0.04"/></geometry>
    </collision>
  </link>
</robot>
