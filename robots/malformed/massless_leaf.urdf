<?xml version="1.0"?>
<!-- NEGATIVE TEST: joint_1 moves link_1, which has no <inertial> and no children: the joint has zero inertia (D = 0) -->
<robot name="massless_leaf">
  <link name="base_link"/>
  <link name="link_1"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
