<?xml version="1.0"?>
<!-- NEGATIVE TEST: link_1: the diagonal (1, 2, 2) passes a diagonal-only triangle test, but the principal moments are (1, 1, 3), which violate it (the (1,1,3) tensor rotated 45 deg about x) -->
<robot name="bad_inertia_rotated">
  <link name="base_link"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="1" izz="2"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
