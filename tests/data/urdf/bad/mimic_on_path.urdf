<?xml version="1.0"?>
<!-- The second joint of the path mimics the first. -->
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="leader" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="follower" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="leader" multiplier="2" offset="0"/>
  </joint>
</robot>
