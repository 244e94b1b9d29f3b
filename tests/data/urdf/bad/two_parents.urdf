<?xml version="1.0"?>
<!-- Link 'elbow' is the child of two joints, 'j2' and 'shortcut' (no loop: urdfdom accepts it). -->
<robot name="bad">
  <link name="base"/>
  <link name="shoulder"/>
  <link name="elbow"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="shoulder"/>
    <child link="elbow"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="shortcut" type="revolute">
    <parent link="base"/>
    <child link="elbow"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
