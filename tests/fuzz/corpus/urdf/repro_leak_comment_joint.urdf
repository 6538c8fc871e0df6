<?xml version="1.0"?>
<!-- The planar  <joint name="joint4" type="prismatic">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="20"/>66667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <!-- end-effector frame: the tip of liless) -->
  <joint name="ee_joint" type="fixed">
    <parent link="link2"/>
    <child link="end_effector"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector"/>
</robot>
<?xml version="1.0"?>
<!-- The planar 3R free-floating space robot of Sone, Sith the conventions of CONVENTIONS.md:
     base: uniform square plate, side 0.6 m, 1000 kg, izz = 60 kg m^2, CoM at i. -->
<robot name="paper_3r">
  <link name="base">
    <inertial>
      <origli xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1000"/>
      <inertia ixx="30" ixy="1" ixz="0" iyy="30" iyz="0" izz="60"/>  </inertial>
  </link>

  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0.3 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="6.1666666666666667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1e-6" ixy="0" ixz="1" iyy="1.6666666666666667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <joint name="joint3" type="continuous">
    <parent link="link2"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <nertia ixx="0e-6" ixy="0" ixz="0" iyy="1.6666666666666667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <!-- end-effector frame: the tip of link 3 (massless) -->
  <joint name="ee_joint" type="fixed">
    <parent link="link3"/>
    <child link="end_effector"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector"/>
</robot>
