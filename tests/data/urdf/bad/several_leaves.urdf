<?xml version="1.0"?>
<!-- Two branches and no tip named: the loader cannot guess which leaf is the tip. -->
<robot name="bad">
  <link name="torso"/>
  <link name="left_hand"/>
  <link name="right_hand"/>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="left_hand"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="right_hand"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
