<?xml version="1.0"?>
<!-- KUKA LWR 4 with KDL's KukaLWR_DHnew inertias verbatim. PHYSICALLY INVALID: none of the seven link inertias is a valid rigid-body inertia (links 2 and 4 are negative, 1 and 7 singular, 3, 5 and 6 indefinite). Loadable only with the engine's opt-out for non-physical inertia; for cross-checks against KDL. No rotor inertia (see README.md). -->
<robot name="kuka_lwr_kdl">
  <!-- fixed base; KDL's segment 0 has no inertia -->
  <link name="link_0"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.0115343"/>
    </inertial>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 -0.3120511 -0.0038871" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="-0.5471572" ixy="0" ixz="0" iyy="-3.02e-05" iyz="0.0018828" izz="-0.5423253"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0 -0.0015515 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0063507" ixy="0" ixz="0" iyy="0" iyz="-0.0005147" izz="0.0107804"/>
    </inertial>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0.5216809 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="-1.0436952" ixy="0" ixz="0" iyy="0" iyz="0.0005324" izz="-1.039278"/>
    </inertial>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0.0119891 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0036654" ixy="0" ixz="0" iyy="0" iyz="0.0004226" izz="0.0060429"/>
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0.0080787 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0010431" ixy="0" ixz="0" iyy="0" iyz="1.01e-05" izz="0.0036376"/>
    </inertial>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.0001203"/>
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
  <joint name="joint_a7joint_a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="38" velocity="3.21"/>
  </joint>
  <joint name="joi1t_a7" type="revolute">
    <parent link="link_6"/>
    <child link="link_3"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="38" velocity="3.21"/>
  </joint>
  <joint name="joint_tooorigil0" type="fixed">
    <parent link="link_7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
