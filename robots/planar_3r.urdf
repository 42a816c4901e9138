<?xml version="1.0"?>
<!-- planar 3R arm in the x-y plane, joints about z; closed-form dynamics in README.md -->
<robot name="planar_3r">
  <!-- fixed mount, 2 kg cube of 0.1 m -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0033333333333333335" ixy="0" ixz="0" iyy="0.0033333333333333335" iyz="0" izz="0.0033333333333333335"/>
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="7.5e-05" ixy="0" ixz="0" iyy="0.125" iyz="0" izz="0.125"/>
    </inertial>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.05333333333333334" iyz="0" izz="0.05333333333333334"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="0.010416666666666666" iyz="0" izz="0.010416666666666666"/>
    </inertial>
  </link>
  <!-- tip of the last link, massless -->
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="10"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="10"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="10"/>
  </joint>
  <joint name="joint_tool0" type="fixed">
    <parent link="link_3"/>
    <child link="tool0"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
