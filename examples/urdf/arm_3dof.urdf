<?xml version="1.0"?>
<!-- A made-up, plausible 3-DOF arm (no real robot, no source to cite): a fixed mounting plate,
     a yaw joint, a shoulder and an elbow pitch joint, and a tool fixed to the forearm. Links have
     full inertia tensors (products of inertia, rotated inertial frames) and offset centres of
     mass, so that the loader's fixed-joint merging and the dynamics are exercised in 3-D.
     Gravity is -z of base_link (ChainSpec's default, 9.81). Base: base_link, tip: tool. -->
<robot name="arm_3dof">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="4.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base_link"/>
    <child link="mount_plate"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
  </joint>
  <link name="mount_plate">
    <inertial>
      <origin xyz="0 0 0.01"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="mount_plate"/>
    <child link="turret"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" velocity="2.0" effort="60"/>
    <dynamics damping="0.8" friction="0.3"/>
  </joint>
  <link name="turret">
    <inertial>
      <origin xyz="0.01 -0.005 0.12" rpy="0.1 0 0.2"/>
      <mass value="2.5"/>
      <inertia ixx="0.014" ixy="0.0004" ixz="-0.0006" iyy="0.013" iyz="0.0003" izz="0.008"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0.03 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" velocity="1.8" effort="80"/>
    <dynamics damping="1.2" friction="0.5"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0.01 0.015" rpy="0 0.05 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0025" ixy="-0.0002" ixz="0.0004" iyy="0.026" iyz="0.0001" izz="0.025"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" velocity="2.5" effort="40"/>
    <dynamics damping="0.6" friction="0.2"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.16 -0.004 0.008" rpy="0.02 0 -0.03"/>
      <mass value="1.1"/>
      <inertia ixx="0.0012" ixy="0.0001" ixz="-0.0002" iyy="0.0105" iyz="0.00005" izz="0.010"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.33 0 0" rpy="0 1.5708 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.35"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
</robot>
