<?xml version="1.0"?>
<!-- Defect: joints 'joint_2' (link_1 -> link_2) and 'joint_3' (link_2 -> link_1) form a cycle that no
     path from the root reaches. urdfdom would keep the cycle of links alive forever (a leak); the
     loader rejects the file first and names both joints. -->
<robot name="joint_cycle">
  <link name="base_link"/>
  <link name="link_1">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="link_2">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="joint_2" type="continuous">
    <parent link="link_1"/><child link="link_2"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="joint_3" type="continuous">
    <parent link="link_2"/><child link="link_1"/><axis xyz="0 0 1"/>
  </joint>
</robot>
