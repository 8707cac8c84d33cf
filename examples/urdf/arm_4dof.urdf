<?xml version="1.0" encoding="utf-8"?>
<!-- arm4: a made-up 4-DOF desktop arm (base yaw, shoulder/elbow/wrist pitch), as a CAD export would give it:
     the arm docs/guide/new-arm.md was tried on by someone who had only the docs.
     Masses and inertias as a CAD material assignment would give them (aluminium links, motors lumped in). -->
<robot name="arm4">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="5.2"/>
      <inertia ixx="0.0139" ixy="0" ixz="0" iyy="0.0139" iyz="0" izz="0.0234"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><mesh filename="package://arm4_description/meshes/base_link.STL"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.095" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="base_yaw" type="revolute">
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="turret"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2.0" effort="40"/>
    <dynamics damping="0.2" friction="0.5"/>
  </joint>

  <link name="turret">
    <inertial>
      <origin xyz="0.005 0 0.07" rpy="0 0 0"/>
      <mass value="3.8"/>
      <inertia ixx="0.0112" ixy="0" ixz="-0.0002" iyy="0.0115" iyz="0" izz="0.0071"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://arm4_description/meshes/turret.STL"/></geometry>
    </visual>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <parent link="turret"/>
    <child link="upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" velocity="2.0" effort="60"/>
    <dynamics damping="0.2" friction="0.6"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.0307" ixy="0" ixz="0" iyy="0.0311" iyz="0" izz="0.0025"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://arm4_description/meshes/upper_arm.STL"/></geometry>
    </visual>
  </link>

  <joint name="elbow_pitch" type="revolute">
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2.5" effort="30"/>
    <dynamics damping="0.1" friction="0.3"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.14" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.0133" ixy="0" ixz="0" iyy="0.0135" iyz="0" izz="0.0011"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://arm4_description/meshes/forearm.STL"/></geometry>
    </visual>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <parent link="forearm"/>
    <child link="wrist"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="3.0" effort="8"/>
    <dynamics damping="0.05" friction="0.1"/>
  </joint>

  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00045" iyz="0" izz="0.00025"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://arm4_description/meshes/wrist.STL"/></geometry>
    </visual>
  </link>

  <joint name="tool_fixed" type="fixed">
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <parent link="wrist"/>
    <child link="tool0"/>
  </joint>

  <link name="tool0">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00012" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="0.00008"/>
    </inertial>
  </link>
</robot>
