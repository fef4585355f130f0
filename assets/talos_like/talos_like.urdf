<?xml version="1.0"?>
<!-- A TALOS-like humanoid (not the real robot's model), written by make_urdf.py from TALOS's
     public figures: 1.72 m tall standing straight (TALOS: 1.75 m), 95 kg, 6-DoF legs (hip yaw,
     roll, pitch, knee, ankle pitch, roll), a 2-DoF torso (yaw, pitch), 7-DoF arms (shoulder
     pitch, roll, yaw, elbow, wrist yaw, roll, pitch) with a 1-DoF gripper, a 2-DoF head. x
     forward, y left, z up; root link base_link on a floating base, its origin at the hip
     axes' height. Thigh 0.38 m, shank 0.325 m, ankle axis 0.107 m above the sole, hip
     axes 0.17 m apart, sole 0.21 x 0.13 m, upper arm 0.3 m, forearm
     0.26 m. Its heavy trunk (batteries, computers) carries 44 of the 95 kg. -->
<robot name="talos_like">
  <material name="talos_grey"><color rgba="0.55 0.57 0.60 1"/></material>
  <material name="talos_dark"><color rgba="0.16 0.17 0.19 1"/></material>
  <material name="talos_orange"><color rgba="0.90 0.45 0.10 1"/></material>
  <material name="talos_sole"><color rgba="0.08 0.08 0.08 1"/></material>

  <link name="base_link">
    <!-- inertia of a solid 0.2 x 0.3 x 0.18 m box -->
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="14"/>
      <inertia ixx="0.1428" ixy="0" ixz="0" iyy="0.0844667" iyz="0" izz="0.151667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.18"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.18"/></geometry>
    </collision>
  </link>
  <!-- left leg: hip yaw, roll, pitch, knee, ankle pitch, roll -->
  <joint name="leg_left_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg_left_1_link"/>
    <origin xyz="0 0.085 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.785398" velocity="4" effort="100"/>
  </joint>
  <link name="leg_left_1_link">
    <!-- inertia of a solid 0.12 x 0.1 x 0.06 m box -->
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.00225" iyz="0" izz="0.00305"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.06"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_2_joint" type="revolute">
    <parent link="leg_left_1_link"/>
    <child link="leg_left_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="4" effort="160"/>
  </joint>
  <link name="leg_left_2_link">
    <!-- inertia of a solid 0.1 x 0.1 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00305" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.0025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_3_joint" type="revolute">
    <parent link="leg_left_2_link"/>
    <child link="leg_left_3_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="0.785398" velocity="5" effort="160"/>
  </joint>
  <link name="leg_left_3_link">
    <!-- inertia of a solid 0.12 x 0.11 x 0.28 m box -->
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0490208" ixy="0" ixz="0" iyy="0.0502667" iyz="0" izz="0.0143542"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.28"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.28"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_4_joint" type="revolute">
    <parent link="leg_left_3_link"/>
    <child link="leg_left_4_link"/>
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="2.617994" velocity="6" effort="300"/>
  </joint>
  <link name="leg_left_4_link">
    <!-- inertia of a solid 0.1 x 0.09 x 0.225 m box -->
    <inertial>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.019575" ixy="0" ixz="0" iyy="0.0202083" iyz="0" izz="0.00603333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.225"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.225"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.03 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
      <material name="talos_orange"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_5_joint" type="revolute">
    <parent link="leg_left_4_link"/>
    <child link="leg_left_5_link"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.785398" velocity="5" effort="160"/>
  </joint>
  <link name="leg_left_5_link">
    <!-- inertia of a solid 0.08 x 0.08 x 0.09 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000604167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000533333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="leg_left_6_joint" type="revolute">
    <parent link="leg_left_5_link"/>
    <child link="leg_left_6_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="4" effort="100"/>
  </joint>
  <link name="leg_left_6_link">
    <!-- inertia of a solid 0.21 x 0.13 x 0.02 m box -->
    <inertial>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021625" ixy="0" ixz="0" iyy="0.0055625" iyz="0" izz="0.007625"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.21 0.13 0.02"/></geometry>
      <material name="talos_sole"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.21 0.13 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.07"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.07"/></geometry>
    </collision>
  </link>
  <!-- sole frame: centre of the sole rectangle, on the ground -->
  <joint name="left_sole_joint" type="fixed">
    <parent link="leg_left_6_link"/>
    <child link="left_sole_link"/>
    <origin xyz="0.02 0 -0.107" rpy="0 0 0"/>
  </joint>
  <link name="left_sole_link">
  </link>
  <!-- right leg: hip yaw, roll, pitch, knee, ankle pitch, roll -->
  <joint name="leg_right_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg_right_1_link"/>
    <origin xyz="0 -0.085 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.349066" velocity="4" effort="100"/>
  </joint>
  <link name="leg_right_1_link">
    <!-- inertia of a solid 0.12 x 0.1 x 0.06 m box -->
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.00225" iyz="0" izz="0.00305"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.06"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_2_joint" type="revolute">
    <parent link="leg_right_1_link"/>
    <child link="leg_right_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="4" effort="160"/>
  </joint>
  <link name="leg_right_2_link">
    <!-- inertia of a solid 0.1 x 0.1 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00305" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.0025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_3_joint" type="revolute">
    <parent link="leg_right_2_link"/>
    <child link="leg_right_3_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="0.785398" velocity="5" effort="160"/>
  </joint>
  <link name="leg_right_3_link">
    <!-- inertia of a solid 0.12 x 0.11 x 0.28 m box -->
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0490208" ixy="0" ixz="0" iyy="0.0502667" iyz="0" izz="0.0143542"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.28"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><box size="0.12 0.11 0.28"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_4_joint" type="revolute">
    <parent link="leg_right_3_link"/>
    <child link="leg_right_4_link"/>
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="2.617994" velocity="6" effort="300"/>
  </joint>
  <link name="leg_right_4_link">
    <!-- inertia of a solid 0.1 x 0.09 x 0.225 m box -->
    <inertial>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.019575" ixy="0" ixz="0" iyy="0.0202083" iyz="0" izz="0.00603333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.225"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1625" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.225"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.03 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
      <material name="talos_orange"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_5_joint" type="revolute">
    <parent link="leg_right_4_link"/>
    <child link="leg_right_5_link"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.785398" velocity="5" effort="160"/>
  </joint>
  <link name="leg_right_5_link">
    <!-- inertia of a solid 0.08 x 0.08 x 0.09 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000604167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000533333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.04" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="leg_right_6_joint" type="revolute">
    <parent link="leg_right_5_link"/>
    <child link="leg_right_6_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" velocity="4" effort="100"/>
  </joint>
  <link name="leg_right_6_link">
    <!-- inertia of a solid 0.21 x 0.13 x 0.02 m box -->
    <inertial>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021625" ixy="0" ixz="0" iyy="0.0055625" iyz="0" izz="0.007625"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.21 0.13 0.02"/></geometry>
      <material name="talos_sole"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.097" rpy="0 0 0"/>
      <geometry><box size="0.21 0.13 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.07"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.07"/></geometry>
    </collision>
  </link>
  <!-- sole frame: centre of the sole rectangle, on the ground -->
  <joint name="right_sole_joint" type="fixed">
    <parent link="leg_right_6_link"/>
    <child link="right_sole_link"/>
    <origin xyz="0.02 0 -0.107" rpy="0 0 0"/>
  </joint>
  <link name="right_sole_link">
  </link>
  <!-- torso yaw, pitch -->
  <joint name="torso_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="torso_1_link"/>
    <origin xyz="0 0 0.17" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" velocity="3" effort="200"/>
  </joint>
  <link name="torso_1_link">
    <!-- inertia of a solid 0.16 x 0.16 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00533333" ixy="0" ixz="0" iyy="0.00533333" iyz="0" izz="0.00853333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.08"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="torso_2_joint" type="revolute">
    <parent link="torso_1_link"/>
    <child link="torso_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799" upper="0.785398" velocity="3" effort="200"/>
  </joint>
  <link name="torso_2_link">
    <!-- inertia of a solid 0.26 x 0.34 x 0.4 m box -->
    <inertial>
      <origin xyz="-0.03 0 0.22" rpy="0 0 0"/>
      <mass value="28"/>
      <inertia ixx="0.643067" ixy="0" ixz="0" iyy="0.531067" iyz="0" izz="0.427467"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.26 0.34 0.4"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.26 0.34 0.4"/></geometry>
    </collision>
  </link>
  <!-- head yaw, pitch -->
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="head_1_link"/>
    <origin xyz="0 0 0.47" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" velocity="3" effort="10"/>
  </joint>
  <link name="head_1_link">
    <!-- inertia of a solid 0.08 x 0.08 x 0.06 m box -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.000416667" iyz="0" izz="0.000533333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.261799" upper="0.785398" velocity="3" effort="10"/>
  </joint>
  <link name="head_2_link">
    <!-- inertia of a solid 0.2 x 0.19 x 0.22 m box -->
    <inertial>
      <origin xyz="0.02 0 0.11" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.021125" ixy="0" ixz="0" iyy="0.0221" iyz="0" izz="0.019025"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.2 0.19 0.22"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.2 0.19 0.22"/></geometry>
    </collision>
  </link>
  <!-- left arm: shoulder pitch, roll, yaw, elbow, wrist yaw, roll, pitch; gripper -->
  <joint name="arm_left_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="arm_left_1_link"/>
    <origin xyz="0 0.25 0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" velocity="3" effort="80"/>
  </joint>
  <link name="arm_left_1_link">
    <!-- inertia of a solid 0.12 x 0.12 x 0.1 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00406667" ixy="0" ixz="0" iyy="0.00406667" iyz="0" izz="0.0048"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_2_joint" type="revolute">
    <parent link="arm_left_1_link"/>
    <child link="arm_left_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="1.658063" velocity="3" effort="80"/>
  </joint>
  <link name="arm_left_2_link">
    <!-- inertia of a solid 0.11 x 0.11 x 0.2 m box -->
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00868333" ixy="0" ixz="0" iyy="0.00868333" iyz="0" izz="0.00403333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_3_joint" type="revolute">
    <parent link="arm_left_2_link"/>
    <child link="arm_left_3_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3" effort="50"/>
  </joint>
  <link name="arm_left_3_link">
    <!-- inertia of a solid 0.1 x 0.1 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00203333" ixy="0" ixz="0" iyy="0.00203333" iyz="0" izz="0.00166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_4_joint" type="revolute">
    <parent link="arm_left_3_link"/>
    <child link="arm_left_4_link"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0.000000" velocity="3" effort="50"/>
  </joint>
  <link name="arm_left_4_link">
    <!-- inertia of a solid 0.07 x 0.07 x 0.2 m box -->
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0056125" ixy="0" ixz="0" iyy="0.0056125" iyz="0" izz="0.001225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="talos_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_5_joint" type="revolute">
    <parent link="arm_left_4_link"/>
    <child link="arm_left_5_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3" effort="20"/>
  </joint>
  <link name="arm_left_5_link">
    <!-- inertia of a solid 0.056 x 0.056 x 0.04 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000157867" ixy="0" ixz="0" iyy="0.000157867" iyz="0" izz="0.000209067"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.04"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_6_joint" type="revolute">
    <parent link="arm_left_5_link"/>
    <child link="arm_left_6_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.396263" upper="1.396263" velocity="3" effort="20"/>
  </joint>
  <link name="arm_left_6_link">
    <!-- inertia of a solid 0.056 x 0.056 x 0.05 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001409" ixy="0" ixz="0" iyy="0.0001409" iyz="0" izz="0.0001568"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.028" length="0.05"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.028" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="arm_left_7_joint" type="revolute">
    <parent link="arm_left_6_link"/>
    <child link="arm_left_7_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221730" upper="1.221730" velocity="3" effort="20"/>
  </joint>
  <link name="arm_left_7_link">
    <!-- inertia of a solid 0.09 x 0.08 x 0.1 m box -->
    <inertial>
      <origin xyz="0 -0.04 -0.08" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00109333" ixy="0" ixz="0" iyy="0.00120667" iyz="0" izz="0.000966667"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.1"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.04 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.1"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_joint" type="revolute">
    <parent link="arm_left_7_link"/>
    <child link="gripper_left_link"/>
    <origin xyz="0.045 -0.04 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0.000000" velocity="2" effort="10"/>
  </joint>
  <link name="gripper_left_link">
    <!-- inertia of a solid 0.02 x 0.04 x 0.06 m box -->
    <inertial>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="3.33333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.04 0.06"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.04 0.06"/></geometry>
    </collision>
  </link>
  <!-- hand frame: contact point on the palm's inner face; its normal is -y -->
  <joint name="left_hand_joint" type="fixed">
    <parent link="arm_left_7_link"/>
    <child link="left_hand_link"/>
    <origin xyz="0 -0.08 -0.06" rpy="0 0 0"/>
  </joint>
  <link name="left_hand_link">
  </link>
  <!-- right arm: shoulder pitch, roll, yaw, elbow, wrist yaw, roll, pitch; gripper -->
  <joint name="arm_right_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="arm_right_1_link"/>
    <origin xyz="0 -0.25 0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" velocity="3" effort="80"/>
  </joint>
  <link name="arm_right_1_link">
    <!-- inertia of a solid 0.12 x 0.12 x 0.1 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00406667" ixy="0" ixz="0" iyy="0.00406667" iyz="0" izz="0.0048"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_2_joint" type="revolute">
    <parent link="arm_right_1_link"/>
    <child link="arm_right_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.658063" upper="0.174533" velocity="3" effort="80"/>
  </joint>
  <link name="arm_right_2_link">
    <!-- inertia of a solid 0.11 x 0.11 x 0.2 m box -->
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00868333" ixy="0" ixz="0" iyy="0.00868333" iyz="0" izz="0.00403333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_3_joint" type="revolute">
    <parent link="arm_right_2_link"/>
    <child link="arm_right_3_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3" effort="50"/>
  </joint>
  <link name="arm_right_3_link">
    <!-- inertia of a solid 0.1 x 0.1 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00203333" ixy="0" ixz="0" iyy="0.00203333" iyz="0" izz="0.00166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_4_joint" type="revolute">
    <parent link="arm_right_3_link"/>
    <child link="arm_right_4_link"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0.000000" velocity="3" effort="50"/>
  </joint>
  <link name="arm_right_4_link">
    <!-- inertia of a solid 0.07 x 0.07 x 0.2 m box -->
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0056125" ixy="0" ixz="0" iyy="0.0056125" iyz="0" izz="0.001225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.2"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="talos_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_5_joint" type="revolute">
    <parent link="arm_right_4_link"/>
    <child link="arm_right_5_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3" effort="20"/>
  </joint>
  <link name="arm_right_5_link">
    <!-- inertia of a solid 0.056 x 0.056 x 0.04 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000157867" ixy="0" ixz="0" iyy="0.000157867" iyz="0" izz="0.000209067"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.04"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_6_joint" type="revolute">
    <parent link="arm_right_5_link"/>
    <child link="arm_right_6_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.396263" upper="1.396263" velocity="3" effort="20"/>
  </joint>
  <link name="arm_right_6_link">
    <!-- inertia of a solid 0.056 x 0.056 x 0.05 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001409" ixy="0" ixz="0" iyy="0.0001409" iyz="0" izz="0.0001568"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.028" length="0.05"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.028" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="arm_right_7_joint" type="revolute">
    <parent link="arm_right_6_link"/>
    <child link="arm_right_7_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221730" upper="1.221730" velocity="3" effort="20"/>
  </joint>
  <link name="arm_right_7_link">
    <!-- inertia of a solid 0.09 x 0.08 x 0.1 m box -->
    <inertial>
      <origin xyz="0 0.04 -0.08" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00109333" ixy="0" ixz="0" iyy="0.00120667" iyz="0" izz="0.000966667"/>
    </inertial>
    <visual>
      <origin xyz="0 0.04 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.1"/></geometry>
      <material name="talos_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.04 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.1"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_joint" type="revolute">
    <parent link="arm_right_7_link"/>
    <child link="gripper_right_link"/>
    <origin xyz="0.045 0.04 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0.000000" velocity="2" effort="10"/>
  </joint>
  <link name="gripper_right_link">
    <!-- inertia of a solid 0.02 x 0.04 x 0.06 m box -->
    <inertial>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="3.33333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.04 0.06"/></geometry>
      <material name="talos_dark"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.04 0.06"/></geometry>
    </collision>
  </link>
  <!-- hand frame: contact point on the palm's inner face; its normal is +y -->
  <joint name="right_hand_joint" type="fixed">
    <parent link="arm_right_7_link"/>
    <child link="right_hand_link"/>
    <origin xyz="0 0.08 -0.06" rpy="0 0 0"/>
  </joint>
  <link name="right_hand_link">
  </link>
</robot>
