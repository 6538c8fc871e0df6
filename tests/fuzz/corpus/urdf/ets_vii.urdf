<?xml version="1.0"?>
<!--
  ets_vii: an approximation of ETS-VII (NASDA's Engineering Test Satellite VII, 1997-99,
  the first free-flying space-robot flight experiments, including Yoshida's reaction
  null-space tests). rnsim (BSD-3-Clause).

  Source: the ETS-VII model of OnOrbitROS (https://github.com/OnOrbitROS/Simulation,
  ets_vii/urdf/ets_vii.xacro, MIT License): the masses, inertia tensors, joint origins and
  axes below are its values (base 2552 kg, inertia 6221 / 3581 / 7073 kg m^2 with products
  54.8 / 118.1 / -16.3; links 35 / 22.7 / 21.4 / 16.8 / 26.2 / 18.1 kg; joint 1 at
  (-0.79, -0.29, 1.0) m in the base frame).

  Assumed here (not in the source):
  - The links' centres of mass. The source's <inertial> elements have no <origin>, which
    would put each CoM on its joint axis; rnsim puts it at the centre of the link's
    visual geometry in the source: link_1 (0.025, 0, 0.25), link_2 (0.125, 0, 0.435),
    link_3 (0.025, 0, 0.35), link_4 (0, 0, 0.127), link_5 (0, 0, 0), link_6 (0.141, 0, 0) m.
  - link_5's product of inertia ixz: the source's -0.231 kg m^2 makes the tensor
    non-physical (principal moments 0.030 / 0.599 / 0.669 fail the triangle inequality,
    0.030 + 0.599 < 0.669; rnsim's loader refuses it). -0.2 kg m^2 is the nearest value
    with the same sign and two significant digits that is physical.
  - The base CoM at the base frame origin (the centre of the 2 m bus), as in the source.
  - The end-effector: a tool frame 0.3 m along link_6's x axis (the end of the source's
    link_6 cylinder, 0.141 + 0.307 / 2 m).
  - pi = 3.14159265 as in the source's xacro.
-->
<robot name="ets_vii">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2552"/>
      <inertia ixx="6221" ixy="54.8" ixz="118.1" iyy="3581" iyz="-16.3" izz="7073"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="-0.79 -0.29 1" rpy="0 0 1.570796325"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.025 0 0.25" rpy="0 0 0"/>
      <mass value="35"/>
      <inertia ixx="1.22" ixy="-0.0731" ixz="0.0007" iyy="0.513" iyz="0.113" izz="1.33"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.15 0 0.35" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.125 0 0.435" rpy="0 0 0"/>
      <mass value="22.7"/>
      <inertia ixx="0.10" ixy="0" ixz="-0.0021" iyy="3.38" iyz="0" izz="3.36"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="-0.125 0 0.87" rpy="1.570796325 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.025 0 0.35" rpy="0 0 0"/>
      <mass value="21.4"/>
      <inertia ixx="0.43" ixy="0" ixz="-0.633" iyy="2.27" iyz="0" izz="1.91"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="-0.262 0 0.63" rpy="-1.570796325 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0.127" rpy="0 0 0"/>
      <mass value="16.8"/>
      <inertia ixx="0.39" ixy="0" ixz="0.0168" iyy="0.396" iyz="0" izz="0.0727"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0.277" rpy="0 0 -1.570796325"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="26.2"/>
      <inertia ixx="0.57" ixy="0" ixz="-0.2" iyy="0.599" iyz="0" izz="0.129"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.225 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" velocity="0.5" effort="1000"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.141 0 0" rpy="0 0 0"/>
      <mass value="18.1"/>
      <inertia ixx="0.17" ixy="0.00078" ixz="-0.015" iyy="0.24" iyz="-0.000137" izz="0.14"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link_6"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
