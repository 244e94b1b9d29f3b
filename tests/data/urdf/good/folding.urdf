<?xml version="1.0"?>
<!-- Fixed joints before, between and after the movable joints, every one with a rotation, so
     that folding them into origins is visible. Tree:
       world -(fixed mount)-> base -(revolute shoulder)-> upper -(fixed elbow_offset)-> bracket
       -(fixed bracket_turn)-> elbow_seat -(prismatic slide)-> slider -(fixed tool_mount)-> tool
     and, off the path, a sensor on `upper` (fixed) and a free flap on `slider` (continuous). -->
<robot name="folding">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/>
  </joint>
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.5" rpy="0 0.4 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="1.5" velocity="2" effort="30"/>
  </joint>
  <link name="upper"/>
  <joint name="elbow_offset" type="fixed">
    <parent link="upper"/>
    <child link="bracket"/>
    <origin xyz="0.25 0 0" rpy="-0.5 0 1.0"/>
  </joint>
  <link name="bracket"/>
  <joint name="bracket_turn" type="fixed">
    <parent link="bracket"/>
    <child link="elbow_seat"/>
    <origin xyz="0 0.05 0" rpy="0 0 -0.7"/>
  </joint>
  <link name="elbow_seat"/>
  <joint name="slide" type="prismatic">
    <parent link="elbow_seat"/>
    <child link="slider"/>
    <origin xyz="0.02 0.03 0.04" rpy="0.3 -0.2 0.1"/>
    <axis xyz="1 1 0"/>
    <limit lower="0" upper="0.3" velocity="0.5" effort="100"/>
  </joint>
  <link name="slider"/>
  <joint name="tool_mount" type="fixed">
    <parent link="slider"/>
    <child link="tool"/>
    <origin xyz="0 0 0.12" rpy="3.14159 0 0"/>
  </joint>
  <link name="tool"/>
  <joint name="sensor_mount" type="fixed">
    <parent link="upper"/>
    <child link="sensor"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor"/>
  <joint name="flap_hinge" type="continuous">
    <parent link="slider"/>
    <child link="flap"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="flap"/>
</robot>
