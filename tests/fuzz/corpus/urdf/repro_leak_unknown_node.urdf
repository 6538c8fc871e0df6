<?xml version="1.0"?>
<!-- The planar 3R free-floating space robot of Sone, Sato, K2, CoM at its centre;
     joint 1 at (0, 0.3) m in the base frame, rpy (0 0 p`)ength, izz = m l^2 / 12;
     end-effector: the tip of link 3. All joint axes are +z (counter-clockwise positive). -->
<robot name="two_tools">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1000"/><   or" <![CDATA[ link="ra">
"0" ixz="0" iyy="30" iyz="0" izz="60"/>
    </inertial>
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
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1.6666666666666667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <joint name="joint2" type="continuous">
    <parent link="link2"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      67" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <joint name="joint3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1.6666666666666667" iyz="0" izz="1.6666666666666667"/>
    </inertial>
  </link>

  <!-- end-effector frame: the tip of link 3 (massless) -->
  <joint name="ee_joint" type="fixed">
    <parent link="link3"/>
    <child link="end_effector"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector"/>
  <joint name="camera_mount" type="fixed">
    <parent link="link1"/>
    <child link="camera"/>
    <origin xyz="0.5 0.1 0" rpy="0 0 0"/>
  </joint>
  <link name="camera"/>
</robot>
