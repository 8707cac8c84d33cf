<?xml version="1.0"?>
<!-- The paper's 2-link planar arm (Planar2Link, (43)-(44)) as a URDF: point masses m1 = m2 =
     0.5 kg at the ends of links of lengths r1 = 1 m and r2 = 0.8 m, both joints about z, links
     along x at q = 0. The planar model's gravity acts along -y of this base frame (g = 9.8):
     set ChainSpec::gravity = (0, -9.8, 0) to reproduce it. No limits: continuous joints. -->
<robot name="planar_2link">
  <link name="base_link"/>
  <joint name="joint1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="1.0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.8 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
