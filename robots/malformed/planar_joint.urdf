<?xml version="1.0"?>
<!-- NEGATIVE TEST: joint slider_plane is planar with a zero axis (a planar joint's axis is its plane's normal) -->
<robot name="planar_joint">
  <link name="base_link"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="slider_plane" type="planar">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 0"/>
  </joint>
</robot>
