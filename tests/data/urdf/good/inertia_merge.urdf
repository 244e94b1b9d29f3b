<?xml version="1.0"?>
<!-- Two bodies welded by a fixed joint, numbers chosen so that the merged inertia can be worked
     out by hand (see load_chain_description_test.cpp, InertiaMerge):
       carrier: m = 1 at its origin, I = diag(1, 1, 1)
       payload: fixed at (1, 0, 0) turned 90 deg about z; m = 1 at its origin, I = diag(1, 2, 3)
                in its own axes, i.e. diag(2, 1, 3) in the carrier's axes
     merged: m = 2, c = (0.5, 0, 0), I = diag(1+2, 1+1, 1+3) + 2 * 1 * diag(0, 0.25, 0.25)
                                        = diag(3, 2.5, 4.5)
     A third link, `ballast`, has its inertial frame turned (rpy) and offset, to test that the
     tensor is rotated into link axes; it is attached through a locked revolute joint. -->
<robot name="inertia_merge">
  <link name="ground">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="ground"/>
    <child link="carrier"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="carrier">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="carrier"/>
    <child link="payload"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="payload">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
  </link>
  <joint name="ballast_pivot" type="revolute">
    <parent link="carrier"/>
    <child link="ballast"/>
    <origin xyz="0 0.5 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="ballast">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.4 0.5"/>
      <mass value="0.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.003" izz="0.025"/>
    </inertial>
  </link>
</robot>
