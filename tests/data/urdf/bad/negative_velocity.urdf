<?xml version="1.0"?>
<!-- A joint with a negative velocity limit. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="prismatic">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" velocity="-3" effort="1"/>
  </joint>
</robot>
