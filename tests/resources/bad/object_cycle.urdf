<?xml version="1.0"?>
<!-- Bad input (object): links b and c are each other's parent; the root a is apart from them. -->
<robot name="object_cycle">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="c"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="b_c" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="c_b" type="fixed"><parent link="c"/><child link="b"/></joint>
</robot>
