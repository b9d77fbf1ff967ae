<?xml version="1.0"?>
<!-- Test arm for eyehand::sim: a 7-DoF arm (LWA-like proportions) on a table,
     a parallel gripper with a mimic finger, a red LED link, and a pan-tilt stereo head. -->
<robot name="eyehand_test_arm">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="led_red"><color rgba="1 0 0 1"/></material>
  <link name="world"/>
  <joint name="world_to_table" type="fixed"><parent link="world"/><child link="table"/><origin xyz="0 0 0"/></joint>
  <link name="table">
    <inertial>
      <origin xyz="0 0 0.775"/>
      <mass value="20"/>
      <inertia ixx="1.07083" ixy="0" ixz="0" iyy="2.40417" iyz="0" izz="3.46667"/>
    </inertial>

    <visual><origin xyz="0 0 0.775"/><geometry><box size="1.2 0.8 0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.775"/><geometry><box size="1.2 0.8 0.05"/></geometry></collision>
  </link>
  <joint name="table_to_pedestal" type="fixed"><parent link="table"/><child link="pedestal"/><origin xyz="-0.3 0 0.8"/></joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="3"/>
      <inertia ixx="0.0073" ixy="0" ixz="0" iyy="0.0073" iyz="0" izz="0.0096"/>
    </inertial>

    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <joint name="pedestal_to_base" type="fixed"><parent link="pedestal"/><child link="arm_base_link"/><origin xyz="0 0 0.1"/></joint>
  <link name="arm_base_link">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="1.5"/>
      <inertia ixx="0.0016625" ixy="0" ixz="0" iyy="0.0016625" iyz="0" izz="0.0027"/>
    </inertial>

    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.06" length="0.05"/></geometry></collision>
  </link>
  <joint name="arm_joint_1" type="revolute"><parent link="arm_base_link"/><child link="arm_link_1"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="150" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_1">
    <inertial>
      <origin xyz="0 0 0.075"/>
      <mass value="3"/>
      <inertia ixx="0.008325" ixy="0" ixz="0" iyy="0.008325" iyz="0" izz="0.0054"/>
    </inertial>
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.06" length="0.15"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.06" length="0.13"/></geometry></collision>
  </link>
  <joint name="arm_joint_2" type="revolute"><parent link="arm_link_1"/><child link="arm_link_2"/><origin xyz="0 0 0.15"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="150" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_2">
    <inertial>
      <origin xyz="0 0 0.075"/>
      <mass value="2.5"/>
      <inertia ixx="0.00625" ixy="0" ixz="0" iyy="0.00625" iyz="0" izz="0.003125"/>
    </inertial>
    <visual><geometry><mesh filename="package://eyehand_test_arm/meshes/upper_arm.obj"/></geometry></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.05" length="0.13"/></geometry></collision>
  </link>
  <joint name="arm_joint_3" type="revolute"><parent link="arm_link_2"/><child link="arm_link_3"/><origin xyz="0 0 0.15"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="80" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_3">
    <inertial>
      <origin xyz="0 0 0.075"/>
      <mass value="2"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0025"/>
    </inertial>
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.05" length="0.15"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.05" length="0.13"/></geometry></collision>
  </link>
  <joint name="arm_joint_4" type="revolute"><parent link="arm_link_3"/><child link="arm_link_4"/><origin xyz="0 0 0.15"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="80" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_4">
    <inertial>
      <origin xyz="0 0 0.075"/>
      <mass value="1.5"/>
      <inertia ixx="0.00357187" ixy="0" ixz="0" iyy="0.00357187" iyz="0" izz="0.00151875"/>
    </inertial>
    <visual><geometry><mesh filename="../meshes/forearm.stl"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.045" length="0.13"/></geometry></collision>
  </link>
  <joint name="arm_joint_5" type="revolute"><parent link="arm_link_4"/><child link="arm_link_5"/><origin xyz="0 0 0.15"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="40" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_5">
    <inertial>
      <origin xyz="0 0 0.075"/>
      <mass value="1"/>
      <inertia ixx="0.00238125" ixy="0" ixz="0" iyy="0.00238125" iyz="0" izz="0.0010125"/>
    </inertial>
    <visual><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.045" length="0.15"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><cylinder radius="0.045" length="0.13"/></geometry></collision>
  </link>
  <joint name="arm_joint_6" type="revolute"><parent link="arm_link_5"/><child link="arm_link_6"/><origin xyz="0 0 0.15"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="40" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_6">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="0.8"/>
      <inertia ixx="0.000986667" ixy="0" ixz="0" iyy="0.000986667" iyz="0" izz="0.00064"/>
    </inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.04" length="0.1"/></geometry><material name="grey"/></visual>
    <collision><geometry><mesh filename="package://eyehand_test_arm/meshes/wrist.stl"/></geometry></collision>
  </link>
  <joint name="arm_joint_7" type="continuous"><parent link="arm_link_6"/><child link="arm_link_7"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit effort="20" velocity="2.0"/><dynamics damping="0.5" friction="0"/></joint>
  <link name="arm_link_7">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.4"/>
      <inertia ixx="0.000243333" ixy="0" ixz="0" iyy="0.000243333" iyz="0" izz="0.00032"/>
    </inertial>
    <visual><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.04" length="0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <joint name="hand_mount" type="fixed"><parent link="arm_link_7"/><child link="hand"/><origin xyz="0 0 0.05"/></joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.6"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.000445" iyz="0" izz="0.00082"/>
    </inertial>
    <visual><origin xyz="0 0 0.025"/><geometry><box size="0.08 0.1 0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.08 0.1 0.05"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic"><parent link="hand"/><child link="finger_left"/><origin xyz="0 0.01 0.05"/><axis xyz="0 1 0"/><limit lower="0" upper="0.03" effort="20" velocity="0.1"/><dynamics damping="1.0"/></joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.005 0.02"/>
      <mass value="0.05"/>
      <inertia ixx="7.08333e-06" ixy="0" ixz="0" iyy="8.33333e-06" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual><origin xyz="0 0.005 0.02"/><geometry><box size="0.02 0.01 0.04"/></geometry></visual>
    <collision><origin xyz="0 0.005 0.02"/><geometry><box size="0.02 0.01 0.04"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic"><parent link="hand"/><child link="finger_right"/><origin xyz="0 -0.01 0.05"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.03" effort="20" velocity="0.1"/><dynamics damping="1.0"/><mimic joint="finger_left_joint" multiplier="1"/></joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.005 0.02"/>
      <mass value="0.05"/>
      <inertia ixx="7.08333e-06" ixy="0" ixz="0" iyy="8.33333e-06" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <visual><origin xyz="0 -0.005 0.02"/><geometry><box size="0.02 0.01 0.04"/></geometry></visual>
    <collision><origin xyz="0 -0.005 0.02"/><geometry><box size="0.02 0.01 0.04"/></geometry></collision>
  </link>
  <joint name="hand_led_joint" type="fixed"><parent link="hand"/><child link="hand_led"/><origin xyz="0 0 0.06"/></joint>
  <link name="hand_led">
    <visual><geometry><sphere radius="0.006"/></geometry><material name="led_red"/></visual>
  </link>
  <joint name="table_to_head_post" type="fixed"><parent link="world"/><child link="head_post"/><origin xyz="0.5 0.5 0.8"/></joint>
  <link name="head_post">
    <inertial>
      <origin xyz="0 0 0.3"/>
      <mass value="2"/>
      <inertia ixx="0.06045" ixy="0" ixz="0" iyy="0.06045" iyz="0" izz="0.0009"/>
    </inertial>
    <collision><origin xyz="0 0 0.3"/><geometry><cylinder radius="0.03" length="0.6"/></geometry></collision>
  </link>
  <joint name="head_pan" type="revolute"><parent link="head_post"/><child link="head_pan_link"/><origin xyz="0 0 0.62" rpy="0 0 -2.356"/><axis xyz="0 0 1"/><limit lower="-2.7" upper="2.7" effort="10" velocity="1.0"/><dynamics damping="0.1"/></joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.5"/>
      <inertia ixx="0.000216667" ixy="0" ixz="0" iyy="0.000216667" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="head_tilt" type="revolute"><parent link="head_pan_link"/><child link="camera_body"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="10" velocity="1.0"/><dynamics damping="0.1"/></joint>
  <link name="camera_body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000906667" ixy="0" ixz="0" iyy="0.000136667" iyz="0" izz="0.000936667"/>
    </inertial>
    <visual><geometry><box size="0.05 0.16 0.04"/></geometry><material name="grey"/></visual>
  </link>
  <joint name="camera_left_joint" type="fixed"><parent link="camera_body"/><child link="camera_left_optical_frame"/><origin xyz="0.025 0.06 0" rpy="-1.5708 0 -1.5708"/></joint>
  <link name="camera_left_optical_frame"/>
  <joint name="camera_right_joint" type="fixed"><parent link="camera_body"/><child link="camera_right_optical_frame"/><origin xyz="0.025 -0.06 0" rpy="-1.5708 0 -1.5708"/></joint>
  <link name="camera_right_optical_frame"/>
</robot>
