<?xml version="1.0"?>
<!-- A 7-DoF arm with Franka Emika Panda kinematics (joint offsets, axes, limits, torque limits)
     and a two-finger parallel gripper, built from primitive shapes. Link inertias include a
     reflected rotor inertia (armature) about each joint axis, as real geared joints have. -->
<robot name="arm7">
  <material name="white"><color rgba="0.92 0.92 0.90 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>

  <link name="link0">
    <inertial><origin xyz="0 0 0.05"/><mass value="4.0"/>
      <inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.075" length="0.14"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.07"/><geometry><cylinder radius="0.075" length="0.14"/></geometry></collision>
  </link>

  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.333" rpy="0 0 0"/><parent link="link0"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0 0 -0.1"/><mass value="4.97"/>
      <inertia ixx="0.70" iyy="0.70" izz="0.30" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.095"/><geometry><cylinder radius="0.065" length="0.19"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.095"/><geometry><cylinder radius="0.065" length="0.19"/></geometry></collision>
  </link>

  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963 0 0"/><parent link="link1"/><child link="link2"/>
    <axis xyz="0 0 1"/><limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0 -0.08 0"/><mass value="0.65"/>
      <inertia ixx="0.30" iyy="0.30" izz="0.30" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.1 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.065" length="0.2"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.12 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.06" length="0.16"/></geometry></collision>
  </link>

  <joint name="joint3" type="revolute">
    <origin xyz="0 -0.316 0" rpy="1.5707963 0 0"/><parent link="link2"/><child link="link3"/>
    <axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.04 0 -0.05"/><mass value="3.23"/>
      <inertia ixx="0.20" iyy="0.20" izz="0.20" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.07"/><geometry><cylinder radius="0.06" length="0.14"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0.0825 0 0"/><geometry><cylinder radius="0.055" length="0.11"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.07"/><geometry><cylinder radius="0.055" length="0.12"/></geometry></collision>
  </link>

  <joint name="joint4" type="revolute">
    <origin xyz="0.0825 0 0" rpy="1.5707963 0 0"/><parent link="link3"/><child link="link4"/>
    <axis xyz="0 0 1"/><limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="-0.04 0.05 0"/><mass value="3.59"/>
      <inertia ixx="0.20" iyy="0.20" izz="0.20" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.0825 0.09 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.055" length="0.14"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.0825 0.11 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>

  <joint name="joint5" type="revolute">
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963 0 0"/><parent link="link4"/><child link="link5"/>
    <axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="0 0.03 -0.12"/><mass value="1.23"/>
      <inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.14"/><geometry><cylinder radius="0.05" length="0.2"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.045" length="0.14"/></geometry></collision>
  </link>

  <joint name="joint6" type="revolute">
    <origin xyz="0 0 0" rpy="1.5707963 0 0"/><parent link="link5"/><child link="link6"/>
    <axis xyz="0 0 1"/><limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0.04 0 0"/><mass value="1.67"/>
      <inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0.06 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.04" length="0.06"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.01 0 0"/><geometry><cylinder radius="0.045" length="0.08"/></geometry></collision>
  </link>

  <joint name="joint7" type="revolute">
    <origin xyz="0.088 0 0" rpy="1.5707963 0 0"/><parent link="link6"/><child link="link7"/>
    <axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="link7">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.74"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.045" length="0.13"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.04" length="0.08"/></geometry></collision>
  </link>

  <joint name="hand_joint" type="fixed">
    <origin xyz="0 0 0.107" rpy="0 0 -0.7853982"/><parent link="link7"/><child link="hand"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.73"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.03"/><geometry><box size="0.05 0.2 0.06"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.05 0.2 0.05"/></geometry></collision>
  </link>

  <joint name="finger_joint1" type="prismatic">
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><parent link="hand"/><child link="left_finger"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="70" velocity="0.2"/>
  </joint>
  <link name="left_finger">
    <inertial><origin xyz="0 0.01 0.03"/><mass value="0.1"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.0075 0.027"/><geometry><box size="0.02 0.015 0.054"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0.0075 0.027"/><geometry><box size="0.02 0.015 0.054"/></geometry></collision>
  </link>

  <joint name="finger_joint2" type="prismatic">
    <origin xyz="0 0 0.0584" rpy="0 0 0"/><parent link="hand"/><child link="right_finger"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="70" velocity="0.2"/>
  </joint>
  <link name="right_finger">
    <inertial><origin xyz="0 -0.01 0.03"/><mass value="0.1"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.0075 0.027"/><geometry><box size="0.02 0.015 0.054"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 -0.0075 0.027"/><geometry><box size="0.02 0.015 0.054"/></geometry></collision>
  </link>
</robot>
