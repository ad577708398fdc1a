<?xml version="1.0" encoding="utf-8"?>
<!-- A test arm that uses every URDF feature the importer reads (tests/io/test_urdf.py).
     Chain world_base -> flange: j1 (revolute), j2 (continuous, off-axis axis),
     cover_mount (fixed, mid-chain), j3 (prismatic, non-unit axis), j4 (revolute, off-axis),
     flange_mount (fixed, the tool). Off the chain: sensor_joint (a branch, with a fixed
     sensor_cap), finger_left_joint and its mimic finger_right_joint. -->
<robot name="feature_arm">
  <material name="grey">
    <color rgba="0.5 0.5 0.5 1"/>
  </material>

  <link name="world_base">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="20"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://raums_test_meshes/tetra.stl" scale="0.3 0.3 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.3 0.3 0.1"/></geometry>
    </collision>
  </link>

  <joint name="pedestal_mount" type="fixed">
    <parent link="world_base"/>
    <child link="pedestal"/>
    <origin xyz="0.01 -0.02 0.1" rpy="0 0 0.3"/>
  </joint>

  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="5"/>
      <inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="j1" type="revolute">
    <parent link="pedestal"/>
    <child link="link1"/>
    <origin xyz="0 0 0.2" rpy="0.1 -0.05 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="2.1"/>
    <dynamics damping="0.5" friction="1.2"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.01 0.02 0.12" rpy="0.4 -0.3 1.1"/>
      <mass value="3.7"/>
      <inertia ixx="0.05" iyy="0.04" izz="0.02" ixy="0.003" ixz="-0.002" iyz="0.001"/>
    </inertial>
    <!-- visual only: used as the collision shape too -->
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
    </visual>
  </link>

  <joint name="j2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.05 0 0.25" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0.3 -0.5 0.8"/>
    <limit effort="90" velocity="1.5"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.15 0.01 -0.02" rpy="-0.7 0.2 0.35"/>
      <mass value="2.5"/>
      <inertia ixx="0.01" iyy="0.09" izz="0.085" ixy="-0.001" ixz="0.002" iyz="0.0005"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/tetra.stl" scale="0.3 0.05 0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0.1 0"/>
      <geometry><box size="0.3 0.06 0.06"/></geometry>
    </collision>
  </link>

  <!-- a fixed joint in the middle of the chain -->
  <joint name="cover_mount" type="fixed">
    <parent link="link2"/>
    <child link="link2_cover"/>
    <origin xyz="0.3 0.02 -0.01" rpy="0.2 0.5 -0.4"/>
  </joint>

  <link name="link2_cover">
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="1.2 0.1 -0.6"/>
      <mass value="1.1"/>
      <inertia ixx="0.004" iyy="0.003" izz="0.002" ixy="0.0002" ixz="0.0001" iyz="-0.0003"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0.02 0.03" rpy="0.3 -0.2 0.1"/>
      <geometry><mesh filename="meshes/tetra.stl" scale="0.1 0.2 -0.15"/></geometry>
    </collision>
  </link>

  <joint name="j3" type="prismatic">
    <parent link="link2_cover"/>
    <child link="link3"/>
    <origin xyz="0.1 0 0" rpy="0 0.3 0"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.1" upper="0.4" effort="300" velocity="0.5"/>
  </joint>

  <link name="link3">
    <inertial>
      <origin xyz="0.05 0 0.01" rpy="0 0 0.25"/>
      <mass value="1.6"/>
      <inertia ixx="0.003" iyy="0.02" izz="0.021" ixy="0" ixz="0.0004" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>

  <!-- a branch off the chain -->
  <joint name="sensor_joint" type="revolute">
    <parent link="link3"/>
    <child link="sensor"/>
    <origin xyz="0 0.1 0.05" rpy="0 0 1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>

  <link name="sensor">
    <inertial>
      <origin xyz="0.01 0.01 0" rpy="0.5 0.5 0.5"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" iyy="0.0003" izz="0.0002" ixy="0" ixz="0" iyz="0.00001"/>
    </inertial>
    <collision>
      <geometry><box size="0.04 0.04 0.02"/></geometry>
    </collision>
  </link>

  <joint name="sensor_cap_mount" type="fixed">
    <parent link="sensor"/>
    <child link="sensor_cap"/>
    <origin xyz="0 0 0.02" rpy="0 0.2 0"/>
  </joint>

  <link name="sensor_cap">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.1"/>
      <inertia ixx="0.00002" iyy="0.00002" izz="0.00003" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.2 0 0" rpy="0 -1.2 0.7"/>
    <axis xyz="0 -0.6 0.8"/>
    <limit lower="-2" upper="2" effort="40" velocity="3"/>
  </joint>

  <link name="link4">
    <inertial>
      <origin xyz="0 0.01 0.04" rpy="0.1 0.2 0.3"/>
      <mass value="0.9"/>
      <inertia ixx="0.002" iyy="0.0021" izz="0.0009" ixy="0.0001" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>

  <!-- a gripper: one finger, and one that mimics it -->
  <joint name="finger_left_joint" type="prismatic">
    <parent link="link4"/>
    <child link="finger_left"/>
    <origin xyz="0 0.01 0.09"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>

  <link name="finger_left">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" iyy="0.00001" izz="0.000005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.01 0.01 0.04"/></geometry>
    </visual>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="link4"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.01 0.09"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger_left_joint"/>
  </joint>

  <link name="finger_right">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" iyy="0.00001" izz="0.000005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="flange_mount" type="fixed">
    <parent link="link4"/>
    <child link="flange"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.5"/>
  </joint>

  <link name="flange"/>

  <transmission name="j1_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="j1_motor"><mechanicalReduction>100</mechanicalReduction></actuator>
  </transmission>
</robot>
