<?xml version="1.0"?>
<!--
  chain10: a 10-DOF serial arm on a satellite, for pose (position + orientation) tasks of the
  reactionless laws: 10 joints - 3 leave a 7-dimensional reaction null space, more than the
  6 task dimensions. A test robot (tests/cli/cases), no flight hardware. rnsim (BSD-3-Clause).
  - Base: a 2 m cube of 1200 kg, principal inertias 850 / 760 / 800 kg m^2 (as models/sat7.urdf).
  - Arm: axes z y x y z y x y z y (all zero angles = arm straight along the base's +z),
    joint-to-joint offsets 0.40 ... 0.10 m, link masses 30 ... 2 kg (151 kg), each link a
    uniform cylinder of radius 0.10 m from its joint to the next (I_zz = m r^2 / 2,
    I_xx = I_yy = m (3 r^2 + L^2) / 12 about the CoM at L / 2).
  - Joint 1 on the top face, 0.5 m off-centre; tool frame "tool" 0.08 m beyond joint 10.
-->
<robot name="chain10">
  <link name="satellite">
    <inertial>
      <origin xyz="0.02 -0.01 0.05" rpy="0 0 0"/>
      <mass value="1200"/>
      <inertia ixx="850" ixy="12" ixz="-8" iyy="760" iyz="5" izz="800"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="satellite"/>
    <child link="link1"/>
    <origin xyz="0.5 0 1.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.200" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="0.47500" ixy="0" ixz="0" iyy="0.47500" iyz="0" izz="0.15000"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.200" rpy="0 0 0"/>
      <mass value="28"/>
      <inertia ixx="0.44333" ixy="0" ixz="0" iyy="0.44333" iyz="0" izz="0.14000"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="24"/>
      <inertia ixx="0.30500" ixy="0" ixz="0" iyy="0.30500" iyz="0" izz="0.12000"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.25417" ixy="0" ixz="0" iyy="0.25417" iyz="0" izz="0.10000"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.150" rpy="0 0 0"/>
      <mass value="16"/>
      <inertia ixx="0.16000" ixy="0" ixz="0" iyy="0.16000" iyz="0" izz="0.08000"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.150" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.12000" ixy="0" ixz="0" iyy="0.12000" iyz="0" izz="0.06000"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="9"/>
      <inertia ixx="0.06938" ixy="0" ixz="0" iyy="0.06938" iyz="0" izz="0.04500"/>
    </inertial>
  </link>
  <joint name="joint8" type="revolute">
    <parent link="link7"/>
    <child link="link8"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link8">
    <inertial>
      <origin xyz="0 0 0.100" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.03500" ixy="0" ixz="0" iyy="0.03500" iyz="0" izz="0.03000"/>
    </inertial>
  </link>
  <joint name="joint9" type="revolute">
    <parent link="link8"/>
    <child link="link9"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link9">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.01750" ixy="0" ixz="0" iyy="0.01750" iyz="0" izz="0.02000"/>
    </inertial>
  </link>
  <joint name="joint10" type="revolute">
    <parent link="link9"/>
    <child link="link10"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.5" effort="200"/>
  </joint>
  <link name="link10">
    <inertial>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00667" ixy="0" ixz="0" iyy="0.00667" iyz="0" izz="0.01000"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link10"/>
    <child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
