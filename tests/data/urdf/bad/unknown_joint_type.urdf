<?xml version="1.0"?>
<!-- A joint type URDF does not define. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="spherical">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
