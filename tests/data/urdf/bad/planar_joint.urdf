<?xml version="1.0"?>
<!-- A planar joint on the path from root to tip. -->
<robot name="bad">
  <link name="floor"/>
  <link name="puck"/>
  <link name="top"/>
  <joint name="glide" type="planar">
    <parent link="floor"/>
    <child link="puck"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="cap" type="fixed">
    <parent link="puck"/>
    <child link="top"/>
  </joint>
</robot>
