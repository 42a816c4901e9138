<?xml version="1.0"?>
<!-- 12-DoF biped (6 revolute joints per leg) with a revolute torso yaw: 13 movable joints. Root `pelvis`
     is meant to get a free-flyer (6-DoF floating) root joint at load time; the file itself has none.
     Frames: x forward, y left, z up; every joint frame is parallel to the pelvis frame at q = 0.
     Massless sole frames `left_sole` / `right_sole` at the bottom centre of each foot, z = -0.85 m
     below the pelvis origin at q = 0. All inertias are uniform solids about their centre. See README.md. -->
<robot name="biped">
  <!-- root; a free-flyer joint is attached to it by the loader -->
  <!-- solid box 0.16 x 0.26 x 0.12 m (x y z), 8 kg, centred on the link origin -->
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.05466666666666667" ixy="0" ixz="0" iyy="0.02666666666666667" iyz="0" izz="0.06213333333333333"/>
    </inertial>
  </link>
  <!-- left leg -->
  <!-- solid cylinder r 0.04 m, h 0.05 m, axis z, 0.8 kg, between the hip yaw and hip roll joints -->
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048666666666666666" ixy="0" ixz="0" iyy="0.00048666666666666666" iyz="0" izz="0.00064"/>
    </inertial>
  </link>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.8" effort="40" velocity="6"/>
  </joint>
  <!-- solid box 0.08 x 0.06 x 0.08 m (x y z), 1 kg, centred on the hip roll/pitch crossing -->
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0008333333333333334" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0008333333333333334"/>
    </inertial>
  </link>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.8" effort="80" velocity="6"/>
  </joint>
  <!-- solid cylinder r 0.05 m, h 0.35 m, axis z, 3 kg, from the hip pitch axis down to the knee axis -->
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0325" ixy="0" ixz="0" iyy="0.0325" iyz="0" izz="0.00375"/>
    </inertial>
  </link>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="120" velocity="8"/>
  </joint>
  <!-- solid cylinder r 0.04 m, h 0.35 m, axis z, 2 kg, from the knee axis down to the ankle pitch axis -->
  <link name="left_shank">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.02121666666666667" ixy="0" ixz="0" iyy="0.02121666666666667" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="120" velocity="8"/>
  </joint>
  <!-- solid box 0.06 x 0.05 x 0.04 m (x y z), 0.4 kg, centred on the ankle pitch/roll crossing -->
  <link name="left_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00013666666666666666" ixy="0" ixz="0" iyy="0.00017333333333333334" iyz="0" izz="0.00020333333333333333"/>
    </inertial>
  </link>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_shank"/>
    <child link="left_ankle_link"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="80" velocity="8"/>
  </joint>
  <!-- solid box 0.22 x 0.10 x 0.04 m (x y z), 0.8 kg, centre (0.03, 0, -0.04): spans x -0.08..0.14, z -0.06..-0.02 below the ankle axes -->
  <link name="left_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0007733333333333333" ixy="0" ixz="0" iyy="0.0033333333333333335" iyz="0" izz="0.0038933333333333333"/>
    </inertial>
  </link>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle_link"/>
    <child link="left_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="40" velocity="8"/>
  </joint>
  <!-- massless sole frame: bottom centre of the foot box, for contact constraints and wrenches -->
  <link name="left_sole"/>
  <joint name="left_sole_joint" type="fixed">
    <parent link="left_foot"/>
    <child link="left_sole"/>
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- right leg: the left leg mirrored in y (same axes, mirrored yaw/roll limits) -->
  <!-- solid cylinder r 0.04 m, h 0.05 m, axis z, 0.8 kg, between the hip yaw and hip roll joints -->
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00048666666666666666" ixy="0" ixz="0" iyy="0.00048666666666666666" iyz="0" izz="0.00064"/>
    </inertial>
  </link>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.5" effort="40" velocity="6"/>
  </joint>
  <!-- solid box 0.08 x 0.06 x 0.08 m (x y z), 1 kg, centred on the hip roll/pitch crossing -->
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0008333333333333334" ixy="0" ixz="0" iyy="0.0010666666666666667" iyz="0" izz="0.0008333333333333334"/>
    </inertial>
  </link>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.4" effort="80" velocity="6"/>
  </joint>
  <!-- solid cylinder r 0.05 m, h 0.35 m, axis z, 3 kg, from the hip pitch axis down to the knee axis -->
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0325" ixy="0" ixz="0" iyy="0.0325" iyz="0" izz="0.00375"/>
    </inertial>
  </link>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="120" velocity="8"/>
  </joint>
  <!-- solid cylinder r 0.04 m, h 0.35 m, axis z, 2 kg, from the knee axis down to the ankle pitch axis -->
  <link name="right_shank">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.02121666666666667" ixy="0" ixz="0" iyy="0.02121666666666667" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="120" velocity="8"/>
  </joint>
  <!-- solid box 0.06 x 0.05 x 0.04 m (x y z), 0.4 kg, centred on the ankle pitch/roll crossing -->
  <link name="right_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00013666666666666666" ixy="0" ixz="0" iyy="0.00017333333333333334" iyz="0" izz="0.00020333333333333333"/>
    </inertial>
  </link>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_shank"/>
    <child link="right_ankle_link"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="80" velocity="8"/>
  </joint>
  <!-- solid box 0.22 x 0.10 x 0.04 m (x y z), 0.8 kg, centre (0.03, 0, -0.04): spans x -0.08..0.14, z -0.06..-0.02 below the ankle axes -->
  <link name="right_foot">
    <inertial>
      <origin xyz="0.03 0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0007733333333333333" ixy="0" ixz="0" iyy="0.0033333333333333335" iyz="0" izz="0.0038933333333333333"/>
    </inertial>
  </link>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle_link"/>
    <child link="right_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="40" velocity="8"/>
  </joint>
  <!-- massless sole frame: bottom centre of the foot box, for contact constraints and wrenches -->
  <link name="right_sole"/>
  <joint name="right_sole_joint" type="fixed">
    <parent link="right_foot"/>
    <child link="right_sole"/>
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- torso on a yaw joint at the top of the pelvis -->
  <!-- solid box 0.18 x 0.28 x 0.36 m (x y z), 7 kg, centre 0.18 m above the torso_yaw axis (stands for chest, arms and head) -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <mass value="7"/>
      <inertia ixx="0.12133333333333333" ixy="0" ixz="0" iyy="0.0945" iyz="0" izz="0.06463333333333333"/>
    </inertial>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="60" velocity="4"/>
  </joint>
</robot>
