<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 4-DOF rolling bridge (overhead crane) made of primitives for the RoBr problem (Sahbani et al., IROS 2002,
     Fig. 8 bottom): bridge along x, trolley along y, hoist along z, hook yaw. The root is placed at the rail
     height (3 m) by the problem's base_pose; the hook frame is at root + (x, y, z) with z in [-2.45, -1.0]
     (hook 0.55 m to 2.0 m above the floor). The hoist rod (radius 0.04 m) goes from the hook up through the
     trolley; the bridge beam is offset by 0.3 m in x so the rod passes beside it. The hook is a crossbar with
     two fingers 0.09 m apart inside that straddle a ring's bar; gripper frame 0.10 m below the hook frame. -->
<robot name="rolling_bridge">
  <link name="rail"/>
  <joint name="bridge" type="prismatic">
    <parent link="rail"/>
    <child link="bridge_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-4.0" upper="4.0" effort="1000" velocity="0.5"/>
  </joint>
  <link name="bridge_link">
    <collision>
      <origin xyz="0.3 0 0.3"/>
      <geometry><box size="0.2 4.4 0.2"/></geometry>
    </collision>
  </link>
  <joint name="trolley" type="prismatic">
    <parent link="bridge_link"/>
    <child link="trolley_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="1000" velocity="0.5"/>
  </joint>
  <link name="trolley_link">
    <collision>
      <origin xyz="0.1 0 0.1"/>
      <geometry><box size="0.5 0.3 0.15"/></geometry>
    </collision>
  </link>
  <joint name="hoist" type="prismatic">
    <parent link="trolley_link"/>
    <child link="hoist_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.45" upper="-1.0" effort="1000" velocity="0.5"/>
  </joint>
  <link name="hoist_link">
    <collision>
      <origin xyz="0 0 1.25"/>
      <geometry><cylinder radius="0.04" length="2.4"/></geometry>
    </collision>
  </link>
  <joint name="hook_yaw" type="revolute">
    <parent link="hoist_link"/>
    <child link="hook"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="100" velocity="1"/>
  </joint>
  <link name="hook">
    <collision>
      <origin xyz="0 0 -0.015"/>
      <geometry><box size="0.14 0.06 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.055 0 -0.09"/>
      <geometry><box size="0.02 0.04 0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.055 0 -0.09"/>
      <geometry><box size="0.02 0.04 0.12"/></geometry>
    </collision>
  </link>
</robot>
