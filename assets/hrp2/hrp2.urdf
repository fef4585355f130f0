<?xml version="1.0"?>
<!-- An HRP-2-like humanoid (not the real robot's model): public figures of HRP-2, primitives
     only. x forward, y left, z up. Root link "waist" on a floating base; its origin is at the
     hip pitch axes' height. Thigh = shank = 0.3 m, ankle axis 0.105 m above the sole, sole
     0.24 x 0.138 m reaching 0.135 m ahead of and 0.105 m behind the ankle, hip/ankle axes
     0.19 m apart, 1.54 m tall standing straight, 58 kg. Pitch joints turn about +y, roll
     about +x, yaw about +z. Half-sitting: legs 0 0 -26 50 -24 0 deg (waist 0.6487 m above the
     soles), arms shoulder pitch 15, roll -10 (right) / +10 (left), elbow -30 deg. -->
<robot name="hrp2">
  <material name="hrp2_blue"><color rgba="0.12 0.30 0.72 1"/></material>
  <material name="hrp2_silver"><color rgba="0.78 0.80 0.83 1"/></material>
  <material name="hrp2_dark"><color rgba="0.22 0.23 0.26 1"/></material>
  <material name="hrp2_sole"><color rgba="0.08 0.08 0.08 1"/></material>

  <link name="waist">
    <!-- inertia of a solid 0.22 x 0.26 x 0.18 m box -->
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="13"/>
      <inertia ixx="0.108333" ixy="0" ixz="0" iyy="0.0875333" iyz="0" izz="0.125667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.22 0.26 0.16"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.22 0.26 0.16"/></geometry>
    </collision>
  </link>
  <!-- right leg: hip yaw, roll, pitch, knee, ankle pitch, roll -->
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="waist"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0 -0.095 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.523599" velocity="4" effort="100"/>
  </joint>
  <link name="RLEG_LINK0">
    <!-- inertia of a solid 0.12 x 0.09 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00120833" ixy="0" ixz="0" iyy="0.00173333" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.06"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.06"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.349066" velocity="4" effort="150"/>
  </joint>
  <link name="RLEG_LINK1">
    <!-- inertia of a solid 0.12 x 0.09 x 0.09 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181662" upper="0.733038" velocity="4" effort="250"/>
  </joint>
  <link name="RLEG_LINK2">
    <!-- inertia of a solid 0.11 x 0.1 x 0.3 m box -->
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025525" iyz="0" izz="0.005525"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><box size="0.11 0.1 0.2"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><box size="0.11 0.1 0.2"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" velocity="4" effort="250"/>
  </joint>
  <link name="RLEG_LINK3">
    <!-- inertia of a solid 0.1 x 0.09 x 0.3 m box -->
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01635" ixy="0" ixz="0" iyy="0.0166667" iyz="0" izz="0.00301667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.22"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.733038" velocity="4" effort="150"/>
  </joint>
  <link name="RLEG_LINK4">
    <!-- inertia of a solid 0.08 x 0.08 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
  </link>
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" velocity="4" effort="150"/>
  </joint>
  <link name="RLEG_LINK5">
    <!-- inertia of a solid 0.24 x 0.138 x 0.07 m box -->
    <inertial>
      <origin xyz="0.015 0 -0.07" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0023944" ixy="0" ixz="0" iyy="0.00625" iyz="0" izz="0.0076644"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.24 0.138 0.02"/></geometry>
      <material name="hrp2_sole"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.11 0.09 0.08"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.24 0.138 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.11 0.09 0.08"/></geometry>
    </collision>
  </link>
  <!-- sole frame: centre of the sole rectangle, on the ground -->
  <joint name="right_sole_joint" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="right_sole"/>
    <origin xyz="0.015 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="right_sole">
  </link>
  <!-- left leg: hip yaw, roll, pitch, knee, ankle pitch, roll -->
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="waist"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0 0.095 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523599" upper="0.785398" velocity="4" effort="100"/>
  </joint>
  <link name="LLEG_LINK0">
    <!-- inertia of a solid 0.12 x 0.09 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00120833" ixy="0" ixz="0" iyy="0.00173333" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.06"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.06"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" velocity="4" effort="150"/>
  </joint>
  <link name="LLEG_LINK1">
    <!-- inertia of a solid 0.12 x 0.09 x 0.09 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181662" upper="0.733038" velocity="4" effort="250"/>
  </joint>
  <link name="LLEG_LINK2">
    <!-- inertia of a solid 0.11 x 0.1 x 0.3 m box -->
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025525" iyz="0" izz="0.005525"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><box size="0.11 0.1 0.2"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><box size="0.11 0.1 0.2"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" velocity="4" effort="250"/>
  </joint>
  <link name="LLEG_LINK3">
    <!-- inertia of a solid 0.1 x 0.09 x 0.3 m box -->
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01635" ixy="0" ixz="0" iyy="0.0166667" iyz="0" izz="0.00301667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.22"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.733038" velocity="4" effort="150"/>
  </joint>
  <link name="LLEG_LINK4">
    <!-- inertia of a solid 0.08 x 0.08 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
  </link>
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.349066" velocity="4" effort="150"/>
  </joint>
  <link name="LLEG_LINK5">
    <!-- inertia of a solid 0.24 x 0.138 x 0.07 m box -->
    <inertial>
      <origin xyz="0.015 0 -0.07" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0023944" ixy="0" ixz="0" iyy="0.00625" iyz="0" izz="0.0076644"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.24 0.138 0.02"/></geometry>
      <material name="hrp2_sole"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.11 0.09 0.08"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 -0.095" rpy="0 0 0"/>
      <geometry><box size="0.24 0.138 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.11 0.09 0.08"/></geometry>
    </collision>
  </link>
  <!-- sole frame: centre of the sole rectangle, on the ground -->
  <joint name="left_sole_joint" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="left_sole"/>
    <origin xyz="0.015 0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="left_sole">
  </link>
  <!-- chest yaw, pitch -->
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="waist"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" velocity="3" effort="150"/>
  </joint>
  <link name="CHEST_LINK0">
    <!-- inertia of a solid 0.1 x 0.1 x 0.04 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000966667" ixy="0" ixz="0" iyy="0.000966667" iyz="0" izz="0.00166667"/>
    </inertial>
  </link>
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.087266" upper="1.047198" velocity="3" effort="150"/>
  </joint>
  <link name="CHEST_LINK1">
    <!-- inertia of a solid 0.26 x 0.36 x 0.4 m box -->
    <inertial>
      <origin xyz="-0.02 0 0.22" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.362" ixy="0" ixz="0" iyy="0.2845" iyz="0" izz="0.2465"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.26 0.32 0.4"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <visual>
      <origin xyz="0.1 0 0.33" rpy="0 0 0"/>
      <geometry><box size="0.12 0.3 0.1"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.26 0.32 0.4"/></geometry>
    </collision>
  </link>
  <!-- neck yaw, pitch -->
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="0 0 0.46" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" velocity="3" effort="10"/>
  </joint>
  <link name="HEAD_LINK0">
    <!-- inertia of a solid 0.08 x 0.08 x 0.06 m box -->
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000333333" ixy="0" ixz="0" iyy="0.000333333" iyz="0" izz="0.000426667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.07"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.785398" velocity="3" effort="10"/>
  </joint>
  <link name="HEAD_LINK1">
    <!-- inertia of a solid 0.2 x 0.18 x 0.2 m box -->
    <inertial>
      <origin xyz="0.02 0 0.075" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.0156867" ixy="0" ixz="0" iyy="0.0173333" iyz="0" izz="0.0156867"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.2 0.18 0.2"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0.115 0 0.09" rpy="0 0 0"/>
      <geometry><box size="0.03 0.14 0.06"/></geometry>
      <material name="HEAD_LINK1_color"><color rgba="0.05 0.05 0.08 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.02 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.2 0.18 0.2"/></geometry>
    </collision>
  </link>
  <!-- right arm: shoulder pitch, roll, yaw, elbow, wrist yaw, pitch, gripper -->
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0 -0.25 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" velocity="3" effort="60"/>
  </joint>
  <link name="RARM_LINK0">
    <!-- inertia of a solid 0.1 x 0.1 x 0.1 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
  </link>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.658063" upper="0.174533" velocity="3" effort="60"/>
  </joint>
  <link name="RARM_LINK1">
    <!-- inertia of a solid 0.09 x 0.09 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000604167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="40"/>
  </joint>
  <link name="RARM_LINK2">
    <!-- inertia of a solid 0.09 x 0.09 x 0.22 m box -->
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00753333" ixy="0" ixz="0" iyy="0.00753333" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0" velocity="3" effort="40"/>
  </joint>
  <link name="RARM_LINK3">
    <!-- inertia of a solid 0.08 x 0.08 x 0.22 m box -->
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00456667" ixy="0" ixz="0" iyy="0.00456667" iyz="0" izz="0.00106667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.048" length="0.09"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.048" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="20"/>
  </joint>
  <link name="RARM_LINK4">
    <!-- inertia of a solid 0.07 x 0.07 x 0.04 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001625" ixy="0" ixz="0" iyy="0.0001625" iyz="0" izz="0.000245"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="20"/>
  </joint>
  <!-- the palm stands 7 cm from the wrist axis, outside the forearm, so that it lies flat on a
       face; its pad adds no mass -->
  <link name="RARM_LINK5">
    <!-- inertia of a solid 0.08 x 0.03 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00051" ixy="0" ixz="0" iyy="0.000693333" iyz="0" izz="0.000243333"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0275 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.08 0.085 0.12"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <collision>
      <origin xyz="0 0.0275 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.08 0.085 0.12"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT6" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RARM_LINK6"/>
    <origin xyz="0.045 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0.279253" velocity="2" effort="10"/>
  </joint>
  <link name="RARM_LINK6">
    <!-- inertia of a solid 0.02 x 0.03 x 0.08 m box -->
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.08333e-05" ixy="0" ixz="0" iyy="5.66667e-05" iyz="0" izz="1.08333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.03 0.08"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- hand frame: contact point on the palm's inner face; the face's normal is +y -->
  <joint name="right_hand_joint" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="right_hand"/>
    <origin xyz="0 0.07 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="right_hand">
  </link>
  <!-- left arm: shoulder pitch, roll, yaw, elbow, wrist yaw, pitch, gripper -->
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0 0.25 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" velocity="3" effort="60"/>
  </joint>
  <link name="LARM_LINK0">
    <!-- inertia of a solid 0.1 x 0.1 x 0.1 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
  </link>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="1.658063" velocity="3" effort="60"/>
  </joint>
  <link name="LARM_LINK1">
    <!-- inertia of a solid 0.09 x 0.09 x 0.08 m box -->
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000604167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="40"/>
  </joint>
  <link name="LARM_LINK2">
    <!-- inertia of a solid 0.09 x 0.09 x 0.22 m box -->
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00753333" ixy="0" ixz="0" iyy="0.00753333" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
      <material name="hrp2_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.356194" upper="0" velocity="3" effort="40"/>
  </joint>
  <link name="LARM_LINK3">
    <!-- inertia of a solid 0.08 x 0.08 x 0.22 m box -->
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00456667" ixy="0" ixz="0" iyy="0.00456667" iyz="0" izz="0.00106667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.048" length="0.09"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.048" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="20"/>
  </joint>
  <link name="LARM_LINK4">
    <!-- inertia of a solid 0.07 x 0.07 x 0.04 m box -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001625" ixy="0" ixz="0" iyy="0.0001625" iyz="0" izz="0.000245"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796" upper="1.570796" velocity="3" effort="20"/>
  </joint>
  <!-- the palm stands 7 cm from the wrist axis, outside the forearm, so that it lies flat on a
       face; its pad adds no mass -->
  <link name="LARM_LINK5">
    <!-- inertia of a solid 0.08 x 0.03 x 0.12 m box -->
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00051" ixy="0" ixz="0" iyy="0.000693333" iyz="0" izz="0.000243333"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.0275 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.08 0.085 0.12"/></geometry>
      <material name="hrp2_silver"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0275 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.08 0.085 0.12"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT6" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LARM_LINK6"/>
    <origin xyz="0.045 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0.279253" velocity="2" effort="10"/>
  </joint>
  <link name="LARM_LINK6">
    <!-- inertia of a solid 0.02 x 0.03 x 0.08 m box -->
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.08333e-05" ixy="0" ixz="0" iyy="5.66667e-05" iyz="0" izz="1.08333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.03 0.08"/></geometry>
      <material name="hrp2_dark"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.02 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- hand frame: contact point on the palm's inner face; the face's normal is -y -->
  <joint name="left_hand_joint" type="fixed">
    <parent link="LARM_LINK5"/>
    <child link="left_hand"/>
    <origin xyz="0 -0.07 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="left_hand">
  </link>
</robot>
