<?xml version="1.0"?>
<!-- Defect (found by the URDF fuzzer): 'joint_3' gives link_1, already the child of 'joint_1', a second
     parent further down the chain, closing a loop base_link -> link_1 -> link_2 -> link_1. urdfdom
     fails on it and leaks the loop of links; the loader rejects the file first and names both joints. -->
<robot name="second_parent_loop">
  <link name="base_link"/>
  <link name="link_1">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="link_2">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="joint_1" type="continuous">
    <parent link="base_link"/><child link="link_1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="joint_2" type="continuous">
    <parent link="link_1"/><child link="link_2"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="joint_3" type="continuous">
    <parent link="link_2"/><child link="link_1"/><axis xyz="0 0 1"/>
  </joint>
</robot>
