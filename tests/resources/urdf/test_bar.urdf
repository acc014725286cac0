<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The movable bar of the test problems as a URDF body: 0.6 x 0.04 x 0.04 m, frame at its centre, long along x. -->
<robot name="test_bar">
  <link name="bar">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.04 0.04"/></geometry>
    </collision>
  </link>
</robot>
