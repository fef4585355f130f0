<?xml version="1.0"?>
<!-- A small arm for the tests: revolute, prismatic, continuous and fixed joints, tilted joint
     frames and a tilted axis, every visual shape (box, cylinder, sphere, mesh), named and
     inline materials, inertials with a rotated inertial frame. -->
<robot name="test_arm">
  <material name="steel"><color rgba="0.6 0.62 0.65 1"/></material>
  <material name="orange"><color rgba="1 0.5 0 1"/></material>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="30"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0.2 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.012" ixy="0.001" ixz="0" iyy="0.011" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="slide" type="prismatic">
    <parent link="upper"/>
    <child link="slider"/>
    <origin xyz="0.05 0 0.3" rpy="0 0.4 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" velocity="0.5" effort="100"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.05 0.05"/></geometry>
      <material name="lime"><color rgba="0.5 0.9 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="wrist" type="continuous">
    <parent link="slider"/>
    <child link="hand"/>
    <origin xyz="0.2 0 0" rpy="0.1 -0.2 0.5"/>
    <axis xyz="0 0.6 0.8"/>
    <limit velocity="3.0" effort="10"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0 0 0.04" rpy="0 0 0.7854"/>
  </joint>
  <link name="tool">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="test_arm_tool.obj" scale="1 1 2"/></geometry>
      <material name="orange"/>
    </visual>
  </link>
</robot>
