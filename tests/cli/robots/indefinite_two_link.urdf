<?xml version="1.0"?>
<!-- Loads only with --allow-nonphysical-inertia: link_2 has a negative moment about the axis of
     joint_2, so the articulated inertia of joint_2 is negative and the mass matrix indefinite. -->
<robot name="indefinite_two_link">
  <link name="base_link"/>
  <link name="link_1">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="link_2">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="-0.5"/></inertial>
  </link>
  <joint name="joint_1" type="continuous"><parent link="base_link"/><child link="link_1"/><axis xyz="0 0 1"/></joint>
  <joint name="joint_2" type="continuous"><parent link="link_1"/><child link="link_2"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
