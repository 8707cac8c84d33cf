<?xml version="1.0"?>
<!-- Unimation PUMA 560, rigid-body model (6 revolute joints). Base: base_link, tip: flange.

     Source. B. Armstrong, O. Khatib and J. Burdick, "The explicit dynamic model and inertial
     parameters of the PUMA 560 arm", Proc. IEEE ICRA 1986, pp. 510-518, as tabulated (standard
     DH, "params of 8/95") by P. Corke in the Robotics Toolbox for MATLAB,
     repo petercorke/robotics-toolbox-matlab, file models/mdl_puma560.m (read at commit
     0ed9a00977b8f3d246f1637135200109dd449896), which cites P. Corke and B. Armstrong-Helouvry,
     "A search for consensus among model parameters reported for the PUMA 560 robot", ICRA 1994;
     joint limits there from Wang and Chen, IEEE Trans. RA 7(4), 1991. The same numbers are in
     petercorke/robotics-toolbox-python, roboticstoolbox/models/DH/Puma560.py, except that the
     Python model puts d1 = 0.672 m (mounting surface to shoulder); here d1 = 0 as in the MATLAB
     file, so base_link is at shoulder height (this changes neither M, C nor G).

     Kinematics, standard DH (link i frame: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), theta
     offsets 0, so q = 0 here is Corke's qz, the "L" pose: upper arm along +x, forearm up):
       i      1       2       3        4       5       6
       d      0       0       0.15005  0.4318  0       0      m
       a      0       0.4318  0.0203   0       0       0      m
       alpha  pi/2    0       -pi/2    pi/2    -pi/2   0      rad
     URDF construction (exact): base_link = DH frame 0. Joint i turns about z of the preceding
     frame, so its child "link{i}_rot" is DH frame i-1 rotated by q_i; a fixed joint then carries
     the constant part Tz(d_i) Tx(a_i) Rx(alpha_i) as <origin xyz="a_i 0 d_i" rpy="alpha_i 0 0">
     to the link "link{i}" = DH frame i, and joint i+1 starts at link{i} with an identity origin.
     So each link{i} holds Corke's mass m, COM r and inertia I verbatim, in the DH frame where
     they are given. The loader merges link{i} into link{i}_rot (one rigid body per joint).
     "flange" is fixed to link6 with an identity transform (a6 = d6 = 0): DH frame 6, no mass.

     Inertial data (COM r in link{i} = DH frame i; I diagonal, about the COM, in those axes):
       i   m [kg]  r [m]                       Ixx      Iyy      Izz      [kg m^2]
       1   0       0 0 0                       0        0.35     0
       2   17.4    -0.3638 0.006 0.2275        0.13     0.524    0.539
       3   4.8     -0.0203 -0.0141 0.070       0.066    0.086    0.0125
       4   0.82    0 0.019 0                   1.8e-3   1.3e-3   1.8e-3
       5   0.34    0 0 0                       0.3e-3   0.4e-3   0.3e-3
       6   0.09    0 0 0.032                   0.15e-3  0.15e-3  0.04e-3
     Joint limits qlim [deg]: [-160 160], [-45 225], [-225 45], [-110 170], [-100 100],
     [-266 266], converted to rad below.

     Departures from the source, and why:
     1. Link 1: m1 = 0 is kept (Corke: Armstrong found no value and it does not enter tau_1).
        Its inertia [0 0.35 0] breaks the triangle inequality (0 + 0 < 0.35), which the loader
        rejects. Link 1 only ever turns about z0 = y1, so only Iyy1 = 0.35 enters the dynamics;
        Ixx1 = Izz1 = 0.175 are set (a flat disc normal to y1). This changes nothing: M, C, G
        and the base parameters are the same for any Ixx1, Izz1.
     2. Link 3: Ixx3 + Izz3 = 0.066 + 0.0125 = 0.0785 < Iyy3 = 0.086 breaks the triangle
        inequality: no mass distribution has these moments, and the loader rejects them. Izz3
        is raised from 0.0125 to 0.0200, the smallest change of one moment that makes the
        tensor physical (Ixx3 + Izz3 = Iyy3, a body flat in the x3-z3 plane). Iyy3, the moment
        about the joint 2/3 axes, is kept; Izz3 is about the forearm's axis z3 and enters only
        M11 (by at most 0.0075 kg m^2: 0.24% of M11 = 3.18 kg m^2 at q = 0). Corke's
        models/mdl_puma560akb.m (modified DH, same paper; its y3 and z3 swapped) gives link 3 as
        Ixx 0.066, Iyy 0.0125 (forearm axis), Izz 0.066 (joint 3 axis), i.e. 0.066 in place of
        0.086, which is physical; the standard-DH table of mdl_puma560.m is kept here.
     3. Motor/rotor inertia Jm G^2 (Jm = 200e-6 kg m^2 for joints 1-3, 33e-6 for 4-6; gear
        ratios G = -62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686, i.e. 0.784, 2.325,
        0.577, 0.191, 0.171, 0.194 kg m^2 at the joints) is NOT included: it is not link
        inertia and URDF has no place for it. Corke's rne/inertia include it, so his M(q) is
        ours plus diag(Jm G^2); G(q) is unaffected.
     4. Friction is left out (no <dynamics>): the source gives viscous B and Coulomb Tc
        measured at the motor (motor side, asymmetric Tc), not link-side values.
     5. velocity limits: the source gives none. 3 rad/s (joints 1-3) and 5 rad/s (joints 4-6)
        are ASSUMPTIONS (the toolkit does not use them).
     6. effort limits: the source gives none, and no primary source for peak torques was
        available here. 97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m (joint side) are the values
        often quoted for the PUMA 560 in the trajectory-planning literature, NOT verified:
        treat them as ASSUMPTIONS. They are well above the gravity loads (46.0 N m on joint 2
        and 8.8 N m on joint 3 with the arm stretched out horizontally, Corke's qs). The
        toolkit uses them as torque limits when a scenario gives no limits.torque.
     No visual or collision geometry. Gravity is -z of base_link (the scenario sets it). -->
<robot name="puma560">
  <link name="base_link"/>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="3.0" effort="97.6"/>
  </joint>
  <link name="link1_rot"/>
  <joint name="dh1" type="fixed">
    <parent link="link1_rot"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0.175" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="0.175"/>
    </inertial>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" velocity="3.0" effort="186.4"/>
  </joint>
  <link name="link2_rot"/>
  <joint name="dh2" type="fixed">
    <parent link="link2_rot"/>
    <child link="link2"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="-0.3638 0.006 0.2275" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539"/>
    </inertial>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" velocity="3.0" effort="89.4"/>
  </joint>
  <link name="link3_rot"/>
  <joint name="dh3" type="fixed">
    <parent link="link3_rot"/>
    <child link="link3"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.0203 -0.0141 0.070" rpy="0 0 0"/>
      <mass value="4.8"/>
      <!-- izz: 0.0125 in the source, raised to 0.0200 (departure 2) -->
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.0200"/>
    </inertial>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" velocity="5.0" effort="24.2"/>
  </joint>
  <link name="link4_rot"/>
  <joint name="dh4" type="fixed">
    <parent link="link4_rot"/>
    <child link="link4"/>
    <origin xyz="0 0 0.4318" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0.019 0" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="1.8e-3" ixy="0" ixz="0" iyy="1.3e-3" iyz="0" izz="1.8e-3"/>
    </inertial>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" velocity="5.0" effort="20.1"/>
  </joint>
  <link name="link5_rot"/>
  <joint name="dh5" type="fixed">
    <parent link="link5_rot"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.3e-3" ixy="0" ixz="0" iyy="0.4e-3" iyz="0" izz="0.3e-3"/>
    </inertial>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" velocity="5.0" effort="21.3"/>
  </joint>
  <link name="link6_rot"/>
  <joint name="dh6" type="fixed">
    <parent link="link6_rot"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.15e-3" ixy="0" ixz="0" iyy="0.15e-3" iyz="0" izz="0.04e-3"/>
    </inertial>
  </link>

  <joint name="flange_mount" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
