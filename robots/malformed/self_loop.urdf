<?xml version="1.0"?>
<!-- Defect: joint 'loop' has link_1 as both its parent and its child. urdfdom would build a link
     tree that points at itself and never free it (a leak); the loader rejects the file first. -->
<robot name="self_loop">
  <link name="base_link"/>
  <link name="link_1">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="joint_1" type="continuous">
    <parent link="base_link"/><child link="link_1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="loop" type="continuous">
    <parent link="link_1"/><child link="link_1"/><axis xyz="0 0 1"/>
  </joint>
</robot>
