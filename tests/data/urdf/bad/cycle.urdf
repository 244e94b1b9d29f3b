<?xml version="1.0"?>
<!-- Every link has one parent, yet 'ring_a' and 'ring_b' hang on each other: a cycle beside the
     tree. urdfdom accepts this file; the loader must not. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <link name="ring_a"/>
  <link name="ring_b"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="a_to_b" type="fixed">
    <parent link="ring_a"/>
    <child link="ring_b"/>
  </joint>
  <joint name="b_to_a" type="fixed">
    <parent link="ring_b"/>
    <child link="ring_a"/>
  </joint>
</robot>
