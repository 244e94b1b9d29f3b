<?xml version="1.0"?>
<!-- A joint whose lower limit lies above its upper limit. -->
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="1.5" upper="-1.5" velocity="1" effort="1"/>
  </joint>
</robot>
