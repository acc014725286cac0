<?xml version="1.0"?>
<!-- Bad input: every link has a parent (a -> b -> c -> a): there is no root. -->
<robot name="loop">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="c"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="a_b" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="b_c" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="c_a" type="fixed"><parent link="c"/><child link="a"/></joint>
</robot>
