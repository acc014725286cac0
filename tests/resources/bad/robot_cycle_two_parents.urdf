<?xml version="1.0"?>
<!-- Bad input: the root a leads to b, and b -> c -> d -> b form a cycle: b has two parents. -->
<robot name="cycle">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="c"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="d"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="a_b" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_c" type="revolute">
    <parent link="b"/><child link="c"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="c_d" type="revolute">
    <parent link="c"/><child link="d"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="d_b" type="revolute">
    <parent link="d"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
