<?xml version="1.0"?>
<!--
  conga's dual-arm rig: two Franka Emika Pandas on a table (the layout of franka_ros'
  dual_panda_example, numbers from our reference sheet). Written for conga.

  This file holds only the rig: the world frame, the table and the two mounting frames. Each
  mount is where one copy of ../franka_panda/panda.urdf is bolted on: the arm's panda_link0 frame
  coincides with the mount frame. Keeping the arm out of this file means the Panda is described
  once, in panda.urdf.

  - world: z up, table centred under the origin.
  - table: a 1 x 2 x 1 m box (x, y, z) with its centre at (0, 0, 0.5); its top face is at z = 1.
  - arm1_mount: (0, -0.5, 1), rpy 0.  arm2_mount: (0, +0.5, 1), rpy 0.
  Units: m, rad. The hands sit on each arm's flange turned by -pi/4, as panda.urdf says.

  Reading it in C++ (no new dependency; see README.md):
    conga::urdf::LoadOptions o; o.root_link = "world"; o.tip_link = "arm1_mount";
    Eigen::Isometry3d base1 = conga::urdf::load_chain_description(path, o).base;
-->
<robot name="dual_panda_rig">
  <link name="world"/>

  <joint name="table_joint" type="fixed">
    <parent link="world"/>
    <child link="table"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="table">
    <visual>
      <geometry>
        <box size="1 2 1"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <box size="1 2 1"/>
      </geometry>
    </collision>
  </link>

  <joint name="arm1_mount_joint" type="fixed">
    <parent link="world"/>
    <child link="arm1_mount"/>
    <origin xyz="0 -0.5 1" rpy="0 0 0"/>
  </joint>
  <link name="arm1_mount"/>

  <joint name="arm2_mount_joint" type="fixed">
    <parent link="world"/>
    <child link="arm2_mount"/>
    <origin xyz="0 0.5 1" rpy="0 0 0"/>
  </joint>
  <link name="arm2_mount"/>
</robot>
