<?xml version="1.0"?>
<!-- The KUKA LWR 4 of kuka_lwr.urdf on a mobile platform that moves in the floor plane (x, y and a turn
     about z): a mobile manipulator. See README.md. -->
<robot name="kuka_lwr_mobile">
  <link name="world"/>
  <!-- platform: solid box 0.6 x 0.5 x 0.3 m (x, y, z), 40 kg, COM at its centre, 0.15 m above the floor frame -->
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="1.1333333333333333" ixy="0" ixz="0" iyy="1.5" iyz="0" izz="2.033333333333333"/>
    </inertial>
  </link>
  <!-- planar: translation in the plane normal to the axis (the floor) and a rotation about it -->
  <joint name="base_planar" type="planar">
    <parent link="world"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <!-- the arm stands on top of the platform, 0.1 m ahead of its centre -->
  <joint name="platform_arm_mount" type="fixed">
    <parent link="platform"/>
    <child link="link_0"/>
    <origin xyz="0.1 0 0.3" rpy="0 0 0"/>
  </joint>
  <!-- fixed base: solid cylinder r=0.07 h=0.11 -->
  <link name="link_0">
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0044666666666666665" ixy="0" ixz="0" iyy="0.0044666666666666665" iyz="0" izz="0.0049"/>
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.008466666666666667" ixy="0" ixz="0" iyy="0.008466666666666667" iyz="0" izz="0.0036"/>
    </inertial>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 -0.3120511 -0.0038871" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0168" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0168"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0 -0.0015515 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00555" ixy="0" ixz="0" iyy="0.00555" iyz="0" izz="0.0036"/>
    </inertial>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0.5216809 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01625" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.01625"/>
    </inertial>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0.0119891 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0.0080787 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002916666666666667" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.002916666666666667"/>
    </inertial>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002916666666666667" ixy="0" ixz="0" iyy="0.002916666666666667" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <!-- flange frame, massless -->
  <link name="tool0"/>
  <joint name="joint_a1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.31" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.92"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.92"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0.3999999999999999 1.0717958634011454e-08" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="2.23"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="2.23"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 -0.3899999999999999 1.0450009668161167e-08" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="3.56"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="38" velocity="3.21"/>
  </joint>
  <joint name="joint_a7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="38" velocity="3.21"/>
  </joint>
  <joint name="joint_tool0" type="fixed">
    <parent link="link_7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
