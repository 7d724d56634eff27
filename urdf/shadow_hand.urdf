<?xml version="1.0"?>
<!--
  Shadow Dexterous Hand (right), the TGRL project's own model.

  GENERATED FILE, do not edit: python3 scripts/gen_shadow_hand_urdf.py (writes this file).
  Written from the published numbers collected in shared/reference/shadow-hand.md; no model
  file was copied. Joint and link names follow Shadow Robot's sr_common (rh_ prefix).

  Frames: at zero joint angles fingers point along +z and the palm faces -y (fingers flex
  towards -y); thumb and first finger on +x. Root link rh_forearm. 24 revolute joints
  (rh_WRJ2 ... rh_THJ1); J1 and J2 of each finger are coupled by one actuator in the MuJoCo
  scene (fixed tendon J1+J2), which URDF cannot express. Finger segments are capsules written
  as a cylinder plus two end spheres (URDF has no capsule). Inertias are computed from the
  primitive shapes.
-->
<robot name="shadow_hand">
  <material name="forearm"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="dark"><color rgba="0.12 0.12 0.12 1"/></material>
  <material name="palm"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="seg_a"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="seg_b"><color rgba="0.8 0.8 0.82 1"/></material>
  <material name="metacarpal"><color rgba="0.3 0.3 0.33 1"/></material>
  <link name="rh_forearm">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00901875" ixy="0" ixz="0" iyy="0.00901875" iyz="0" izz="0.0018375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.18"/></geometry>
      <material name="forearm"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="rh_WRJ2" type="revolute">
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <parent link="rh_forearm"/>
    <child link="rh_wrist"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.524" upper="0.175" effort="10" velocity="2"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="rh_wrist">
    <inertial>
      <origin xyz="0 0 0.017" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.125e-05" ixy="0" ixz="0" iyy="3.5625e-05" iyz="0" izz="3.5625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.017" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.017" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="rh_WRJ1" type="revolute">
    <origin xyz="0 0 0.034" rpy="0 0 0"/>
    <parent link="rh_wrist"/>
    <child link="rh_palm"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.698" upper="0.489" effort="10" velocity="2"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="rh_palm">
    <inertial>
      <origin xyz="0.011 0 0.049" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002522" ixy="0" ixz="0" iyy="0.0003425" iyz="0" izz="0.0001145"/>
    </inertial>
    <visual>
      <origin xyz="0.011 0 0.049" rpy="0 0 0"/>
      <geometry><box size="0.064 0.022 0.098"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <origin xyz="0.011 0 0.049" rpy="0 0 0"/>
      <geometry><box size="0.064 0.022 0.098"/></geometry>
    </collision>
  </link>
  <joint name="rh_FFJ4" type="revolute">
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <parent link="rh_palm"/>
    <child link="rh_ffknuckle"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349" upper="0.349" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_ffknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.592e-07" ixy="0" ixz="0" iyy="2.592e-07" iyz="0" izz="2.592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="rh_FFJ3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_ffknuckle"/>
    <child link="rh_ffproximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_ffproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.38679e-06" ixy="0" ixz="0" iyy="9.38679e-06" iyz="0" izz="1.43143e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="rh_FFJ2" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="rh_ffproximal"/>
    <child link="rh_ffmiddle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_ffmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.11713e-06" ixy="0" ixz="0" iyy="2.11713e-06" iyz="0" izz="5.11462e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="rh_FFJ1" type="revolute">
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <parent link="rh_ffmiddle"/>
    <child link="rh_ffdistal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_ffdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.41977e-06" ixy="0" ixz="0" iyy="1.41977e-06" iyz="0" izz="2.78468e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
  </link>
  <joint name="rh_fftip" type="fixed">
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
    <parent link="rh_ffdistal"/>
    <child link="rh_fftip"/>
  </joint>
  <link name="rh_fftip">
  </link>
  <joint name="rh_MFJ4" type="revolute">
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <parent link="rh_palm"/>
    <child link="rh_mfknuckle"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349" upper="0.349" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_mfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.592e-07" ixy="0" ixz="0" iyy="2.592e-07" iyz="0" izz="2.592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="rh_MFJ3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_mfknuckle"/>
    <child link="rh_mfproximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_mfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.38679e-06" ixy="0" ixz="0" iyy="9.38679e-06" iyz="0" izz="1.43143e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="rh_MFJ2" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="rh_mfproximal"/>
    <child link="rh_mfmiddle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_mfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.11713e-06" ixy="0" ixz="0" iyy="2.11713e-06" iyz="0" izz="5.11462e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="rh_MFJ1" type="revolute">
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <parent link="rh_mfmiddle"/>
    <child link="rh_mfdistal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_mfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.41977e-06" ixy="0" ixz="0" iyy="1.41977e-06" iyz="0" izz="2.78468e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
  </link>
  <joint name="rh_mftip" type="fixed">
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
    <parent link="rh_mfdistal"/>
    <child link="rh_mftip"/>
  </joint>
  <link name="rh_mftip">
  </link>
  <joint name="rh_RFJ4" type="revolute">
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <parent link="rh_palm"/>
    <child link="rh_rfknuckle"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349" upper="0.349" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_rfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.592e-07" ixy="0" ixz="0" iyy="2.592e-07" iyz="0" izz="2.592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="rh_RFJ3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_rfknuckle"/>
    <child link="rh_rfproximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_rfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.38679e-06" ixy="0" ixz="0" iyy="9.38679e-06" iyz="0" izz="1.43143e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="rh_RFJ2" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="rh_rfproximal"/>
    <child link="rh_rfmiddle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_rfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.11713e-06" ixy="0" ixz="0" iyy="2.11713e-06" iyz="0" izz="5.11462e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="rh_RFJ1" type="revolute">
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <parent link="rh_rfmiddle"/>
    <child link="rh_rfdistal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_rfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.41977e-06" ixy="0" ixz="0" iyy="1.41977e-06" iyz="0" izz="2.78468e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
  </link>
  <joint name="rh_rftip" type="fixed">
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
    <parent link="rh_rfdistal"/>
    <child link="rh_rftip"/>
  </joint>
  <link name="rh_rftip">
  </link>
  <joint name="rh_LFJ5" type="revolute">
    <origin xyz="-0.033 0 0.0207" rpy="0 0 0"/>
    <parent link="rh_palm"/>
    <child link="rh_lfmetacarpal"/>
    <axis xyz="0.573576 0 0.819152"/>
    <limit lower="0" upper="0.785" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lfmetacarpal">
    <inertial>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.021e-05" ixy="0" ixz="0" iyy="1.021e-05" iyz="0" izz="2.42e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.022 0.06"/></geometry>
      <material name="metacarpal"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.022 0.06"/></geometry>
    </collision>
  </link>
  <joint name="rh_LFJ4" type="revolute">
    <origin xyz="0 0 0.066" rpy="0 0 0"/>
    <parent link="rh_lfmetacarpal"/>
    <child link="rh_lfknuckle"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349" upper="0.349" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.592e-07" ixy="0" ixz="0" iyy="2.592e-07" iyz="0" izz="2.592e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="rh_LFJ3" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_lfknuckle"/>
    <child link="rh_lfproximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.38679e-06" ixy="0" ixz="0" iyy="9.38679e-06" iyz="0" izz="1.43143e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="rh_LFJ2" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="rh_lfproximal"/>
    <child link="rh_lfmiddle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.11713e-06" ixy="0" ixz="0" iyy="2.11713e-06" iyz="0" izz="5.11462e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.008"/></geometry>
    </collision>
  </link>
  <joint name="rh_LFJ1" type="revolute">
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <parent link="rh_lfmiddle"/>
    <child link="rh_lfdistal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_lfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="1.41977e-06" ixy="0" ixz="0" iyy="1.41977e-06" iyz="0" izz="2.78468e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.026"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.007"/></geometry>
    </collision>
  </link>
  <joint name="rh_lftip" type="fixed">
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
    <parent link="rh_lfdistal"/>
    <child link="rh_lftip"/>
  </joint>
  <link name="rh_lftip">
  </link>
  <joint name="rh_THJ5" type="revolute">
    <origin xyz="0.034 -0.009 0.029" rpy="0 0.785398 0"/>
    <parent link="rh_palm"/>
    <child link="rh_thbase"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.047" upper="1.047" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_thbase">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="4.84e-07" ixy="0" ixz="0" iyy="4.84e-07" iyz="0" izz="4.84e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="rh_THJ4" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_thbase"/>
    <child link="rh_thproximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.222" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_thproximal">
    <inertial>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.21578e-05" ixy="0" ixz="0" iyy="1.21578e-05" iyz="0" izz="3.16824e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.038"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.038"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="rh_THJ3" type="revolute">
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <parent link="rh_thproximal"/>
    <child link="rh_thhub"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.209" upper="0.209" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_thhub">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2e-07" ixy="0" ixz="0" iyy="2e-07" iyz="0" izz="2e-07"/>
    </inertial>
  </link>
  <joint name="rh_THJ2" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="rh_thhub"/>
    <child link="rh_thmiddle"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698" upper="0.698" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_thmiddle">
    <inertial>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.32823e-06" ixy="0" ixz="0" iyy="4.32823e-06" iyz="0" izz="1.13394e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.032"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.032"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="seg_b"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </collision>
  </link>
  <joint name="rh_THJ1" type="revolute">
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <parent link="rh_thmiddle"/>
    <child link="rh_thdistal"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.262" upper="1.571" effort="2" velocity="2"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="rh_thdistal">
    <inertial>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.30174e-06" ixy="0" ixz="0" iyy="2.30174e-06" iyz="0" izz="5.70589e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.0275"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.0275"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material name="seg_a"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>
  <joint name="rh_thtip" type="fixed">
    <origin xyz="0 0 0.0275" rpy="0 0 0"/>
    <parent link="rh_thdistal"/>
    <child link="rh_thtip"/>
  </joint>
  <link name="rh_thtip">
  </link>
</robot>
