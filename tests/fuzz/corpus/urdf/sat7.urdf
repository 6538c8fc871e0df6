<?xml version="1.0"?>
<!--
  sat7: a 7-DOF arm on a satellite, the spatial reactionless laws' test robot (7 joints > 3
  leave a 4-dimensional reaction null space). rnsim (BSD-3-Clause).

  Where the numbers come from (no specific flight robot; every value is stated here):
  - Base "satellite": a 2 m cube of 1200 kg. Principal inertias of a uniform cube,
    m a^2 / 6 = 800 kg m^2, then made non-symmetric like a real bus (assumed): 850 / 760 /
    800 kg m^2 with products 12 / -8 / 5 kg m^2; CoM 5 cm off-centre (0.02, -0.01, 0.05) m.
    The base frame is the cube's centre; the URDF inertial excludes the reaction wheels'
    axial inertias (models/sat7_wheels.yaml adds them).
  - Arm: an SRS anthropomorphic arm (axes z y z y z y z, all zero angles = arm straight
    along the base's +z). Joint-to-joint offsets twice those of the KUKA LBR iiwa 14 R820
    URDF (0.1575 ... 0.081 m) and link masses 8x its link masses (a solid scaled by 2:
    4, 4, 3, 2.7, 1.7, 1.8, 0.3 kg -> 32 ... 2.4 kg, 140 kg in all, like ETS-VII's arm).
    Each link a uniform cylinder of radius 0.12 m along its z axis from its joint to the
    next: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + L^2) / 12 about the CoM at L / 2.
  - Joint 1 on the top face, 0.5 m off-centre: (0.5, 0, 1.0) m in the base frame.
  - Tool frame "tool" 0.09 m beyond joint 7 (the scaled iiwa flange).
-->
<robot name="sat7">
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
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.2025" rpy="0 0 0"/>
      <mass value="32"/>
      <inertia ixx="0.5526" ixy="0" ixz="0" iyy="0.5526" iyz="0" izz="0.2304"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.405" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.2045" rpy="0 0 0"/>
      <mass value="32"/>
      <inertia ixx="0.561283" ixy="0" ixz="0" iyy="0.561283" iyz="0" izz="0.2304"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.409" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <mass value="24"/>
      <inertia ixx="0.457922" ixy="0" ixz="0" iyy="0.457922" iyz="0" izz="0.1728"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.431" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.1845" rpy="0 0 0"/>
      <mass value="21.6"/>
      <inertia ixx="0.32285" ixy="0" ixz="0" iyy="0.32285" iyz="0" izz="0.15552"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.369" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <mass value="13.6"/>
      <inertia ixx="0.259489" ixy="0" ixz="0" iyy="0.259489" iyz="0" izz="0.09792"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.431" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.0810" rpy="0 0 0"/>
      <mass value="14.4"/>
      <inertia ixx="0.0833328" ixy="0" ixz="0" iyy="0.0833328" iyz="0" izz="0.10368"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.162" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" velocity="0.3" effort="200"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.0450" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.01026" ixy="0" ixz="0" iyy="0.01026" iyz="0" izz="0.01728"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link7"/>
    <child link="tool"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
