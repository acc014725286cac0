<?xml version="1.0"?>
<!-- A PR2-like robot: a base, a prismatic torso, two 3-joint arms on geometry-less mounts, mimic fingers. -->
<robot name="pr2_like">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.6 0.6 0.2"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_link"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" effort="100" velocity="0.1"/>
  </joint>
  <link name="torso_link">
    <collision><geometry><box size="0.3 0.4 0.6"/></geometry></collision>
  </link>
  <joint name="l_mount_joint" type="fixed">
    <parent link="torso_link"/><child link="l_mount"/><origin xyz="0 0.3 0.2"/>
  </joint>
  <link name="l_mount"/>
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="l_mount"/><child link="l_shoulder_link"/><axis xyz="0 0 1"/>
    <limit lower="-0.7" upper="2.2" effort="30" velocity="2"/>
  </joint>
  <link name="l_shoulder_link">
    <collision><geometry><cylinder radius="0.08" length="0.2"/></geometry></collision>
  </link>
  <joint name="l_elbow_joint" type="revolute">
    <parent link="l_shoulder_link"/><child link="l_forearm_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="0" effort="30" velocity="2"/>
  </joint>
  <link name="l_forearm_link">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.08 0.08"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_forearm_link"/><child link="l_gripper_palm_link"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_l_finger_link"/>
    <origin xyz="0.05 0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <collision><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_r_finger_link"/>
    <origin xyz="0.05 -0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" effort="10" velocity="0.1"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1" offset="0"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <collision><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="r_mount_joint" type="fixed">
    <parent link="torso_link"/><child link="r_mount"/><origin xyz="0 -0.3 0.2"/>
  </joint>
  <link name="r_mount"/>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="r_mount"/><child link="r_shoulder_link"/><axis xyz="0 0 1"/>
    <limit lower="-2.2" upper="0.7" effort="30" velocity="2"/>
  </joint>
  <link name="r_shoulder_link">
    <collision><geometry><cylinder radius="0.08" length="0.2"/></geometry></collision>
  </link>
  <joint name="r_elbow_joint" type="revolute">
    <parent link="r_shoulder_link"/><child link="r_forearm_link"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="0" effort="30" velocity="2"/>
  </joint>
  <link name="r_forearm_link">
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.08 0.08"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_forearm_link"/><child link="r_gripper_palm_link"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>
