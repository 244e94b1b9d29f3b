<?xml version="1.0"?>
<!-- A revolute joint without a limit element. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
