<?xml version="1.0"?>
<!-- fixed-base torso, revolute waist, fixed head, two 4-DoF arms (revolute, revolute, prismatic, revolute). 9 DoF. See README.md. -->
<robot name="torso_two_arms">
  <!-- fixed root -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.603125" ixy="0" ixz="0" iyy="0.528125" iyz="0" izz="0.23125"/>
    </inertial>
  </link>
  <link name="chest">
    <inertial>
      <origin xyz="0.02 0 0.175" rpy="0 0 0.3"/>
      <mass value="10"/>
      <inertia ixx="0.23541666666666666" ixy="0" ixz="0" iyy="0.15416666666666667" iyz="0" izz="0.18541666666666667"/>
    </inertial>
  </link>
  <!-- rigidly attached to chest: merged into chest by the engine -->
  <link name="head">
    <inertial>
      <origin xyz="0.02 0 0.11" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0216004847" ixy="-0.000170941165" ixz="-0.000129265904" iyy="0.0232870431" iyz="0.0012883473" izz="0.0171791389"/>
    </inertial>
  </link>
  <joint name="waist_joint" type="revolute">
    <parent link="torso"/>
    <child link="chest"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="150" velocity="1.5"/>
  </joint>
  <joint name="head_joint" type="fixed">
    <parent link="chest"/>
    <child link="head"/>
    <origin xyz="0 0 0.4" rpy="0 0.15 0"/>
  </joint>
  <link name="left_shoulder_link">
    <inertial>
      <origin xyz="0 0.05 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021875" ixy="0" ixz="0" iyy="0.001875" iyz="0" izz="0.0021875"/>
    </inertial>
  </link>
  <link name="left_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <link name="left_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00652" ixy="0" ixz="0" iyy="0.00652" iyz="0" izz="0.00054"/>
    </inertial>
  </link>
  <link name="left_wrist_link">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0.3 0.2 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0006833333333333333" ixy="0" ixz="0" iyy="0.0005666666666666667" iyz="0" izz="0.0004166666666666667"/>
    </inertial>
  </link>
  <!-- tool frame, massless -->
  <link name="left_tool0"/>
  <joint name="left_shoulder_joint" type="revolute">
    <parent link="chest"/>
    <child link="left_shoulder_link"/>
    <origin xyz="0 0.25 0.3" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="80" velocity="2"/>
  </joint>
  <joint name="left_upper_arm_joint" type="revolute">
    <parent link="left_shoulder_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0.1 0" rpy="0.1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="2"/>
  </joint>
  <joint name="left_forearm_joint" type="prismatic">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.15" effort="200" velocity="0.5"/>
  </joint>
  <joint name="left_wrist_joint" type="revolute">
    <parent link="left_forearm_link"/>
    <child link="left_wrist_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="3"/>
  </joint>
  <joint name="left_tool0_joint" type="fixed">
    <parent link="left_wrist_link"/>
    <child link="left_tool0"/>
    <origin xyz="0 0 -0.08" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="right_shoulder_link">
    <inertial>
      <origin xyz="0 -0.05 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021875" ixy="0" ixz="0" iyy="0.001875" iyz="0" izz="0.0021875"/>
    </inertial>
  </link>
  <link name="right_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0158" ixy="0" ixz="0" iyy="0.0158" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <link name="right_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00652" ixy="0" ixz="0" iyy="0.00652" iyz="0" izz="0.00054"/>
    </inertial>
  </link>
  <link name="right_wrist_link">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="-0.3 0.2 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0006833333333333333" ixy="0" ixz="0" iyy="0.0005666666666666667" iyz="0" izz="0.0004166666666666667"/>
    </inertial>
  </link>
  <!-- tool frame, massless -->
  <link name="right_tool0"/>
  <joint name="right_shoulder_joint" type="revolute">
    <parent link="chest"/>
    <child link="right_shoulder_link"/>
    <origin xyz="0 -0.25 0.3" rpy="0 0 0"/>
    <axis xyz="0 -0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="80" velocity="2"/>
  </joint>
  <joint name="right_upper_arm_joint" type="revolute">
    <parent link="right_shoulder_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 -0.1 0" rpy="-0.1 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="2"/>
  </joint>
  <joint name="right_forearm_joint" type="prismatic">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.15" effort="200" velocity="0.5"/>
  </joint>
  <joint name="right_wrist_joint" type="revolute">
    <parent link="right_forearm_link"/>
    <child link="right_wrist_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="3"/>
  </joint>
  <joint name="right_tool0_joint" type="fixed">
    <parent link="right_wrist_link"/>
    <child link="right_tool0"/>
    <origin xyz="0 0 -0.08" rpy="3.141592653589793 0 0"/>
  </joint>
</robot>
