<?xml version="1.0"?>
<!-- eyehand rig: table, pedestal, 7-DoF LWA-like arm with a parallel gripper and a red
     hand LED, and a pan-tilt stereo head on its own post. SI units, radians.
     Frames, axes, sign conventions and dimensions: assets/README.md.
     Mesh paths are relative to this file (../meshes/...). Inertias are those of the
     collision primitives (solid, uniform density) with the stated masses. -->
<robot name="eyehand_rig">
  <material name="table_wood"><color rgba="0.62 0.46 0.3 1"/></material>
  <material name="pedestal_grey"><color rgba="0.55 0.56 0.58 1"/></material>
  <material name="arm_blue"><color rgba="0.2 0.38 0.7 1"/></material>
  <material name="gripper_grey"><color rgba="0.45 0.46 0.48 1"/></material>
  <material name="finger_dark"><color rgba="0.12 0.12 0.13 1"/></material>
  <material name="post_grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="ptu_black"><color rgba="0.1 0.1 0.11 1"/></material>
  <material name="camera_body"><color rgba="0.8 0.8 0.78 1"/></material>
  <material name="led_red"><color rgba="1 0 0 1"/></material>
  <link name="world"/>
  <link name="table">
    <inertial>
      <origin xyz="0 0 0.65" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="1.7" ixy="0" ixz="0" iyy="3.7" iyz="0" izz="5.2"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/table.obj"/></geometry>
      <material name="table_wood"/>
    </visual>
    <!-- Table top: the visual slab is 0.04 m; the collision box keeps its top surface
         (z = 0.75) and reaches 0.30 m down, so that a fast hand cannot pass through. -->
    <collision>
      <origin xyz="0 0 0.6" rpy="0 0 0"/>
      <geometry><box size="1.2 0.8 0.3"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
  </link>
  <joint name="table_joint" type="fixed">
    <parent link="world"/>
    <child link="table"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.53" ixy="0" ixz="0" iyy="0.5156" iyz="0" izz="0.0656"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/pedestal.obj"/></geometry>
      <material name="pedestal_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <geometry><box size="0.16 0.2 0.7"/></geometry>
    </collision>
  </link>
  <joint name="pedestal_joint" type="fixed">
    <parent link="table"/>
    <child link="pedestal"/>
    <origin xyz="-0.35 0 0.75" rpy="0 0 0"/>
  </joint>
  <link name="arm_base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.006175" ixy="0" ixz="0" iyy="0.006175" iyz="0" izz="0.00735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_base.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_base_joint" type="fixed">
    <parent link="pedestal"/>
    <child link="arm_base_link"/>
    <origin xyz="0.092 0 0.6" rpy="0 1.57079633 0"/>
  </joint>
  <link name="arm_link_1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="3.8"/>
      <inertia ixx="0.0166804167" ixy="0" ixz="0" iyy="0.0166804167" iyz="0" izz="0.0080275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_1.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_1" type="revolute">
    <parent link="arm_base_link"/>
    <child link="arm_link_1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705973" upper="2.96705973" effort="150" velocity="1.5"/>
    <dynamics damping="2" friction="0"/>
  </joint>
  <link name="arm_link_2">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.00722" ixy="0" ixz="0" iyy="0.00722" iyz="0" izz="0.00676"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_2.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1"/>
    <child link="arm_link_2"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.00712864" upper="2.00712864" effort="150" velocity="1.5"/>
    <dynamics damping="2" friction="0"/>
  </joint>
  <link name="arm_link_3">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.0128266667" ixy="0" ixz="0" iyy="0.0128266667" iyz="0" izz="0.00468"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_3.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2"/>
    <child link="arm_link_3"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705973" upper="2.96705973" effort="80" velocity="1.5"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <link name="arm_link_4">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0039125" ixy="0" ixz="0" iyy="0.0039125" iyz="0" izz="0.003025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_4.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3"/>
    <child link="arm_link_4"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.00712864" upper="2.00712864" effort="80" velocity="1.5"/>
    <dynamics damping="1" friction="0"/>
  </joint>
  <link name="arm_link_5">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00633333333" ixy="0" ixz="0" iyy="0.00633333333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_5.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4"/>
    <child link="arm_link_5"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705973" upper="2.96705973" effort="40" velocity="2"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="arm_link_6">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00175" ixy="0" ixz="0" iyy="0.00175" iyz="0" izz="0.0015"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_6.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_6" type="revolute">
    <parent link="arm_link_5"/>
    <child link="arm_link_6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.00712864" upper="2.00712864" effort="40" velocity="2"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="arm_link_7">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0010425" ixy="0" ixz="0" iyy="0.0010425" iyz="0" izz="0.001125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/arm_link_7.obj"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint_7" type="revolute">
    <parent link="arm_link_6"/>
    <child link="arm_link_7"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705973" upper="2.96705973" effort="20" velocity="2"/>
    <dynamics damping="0.3" friction="0"/>
  </joint>
  <link name="gripper_palm">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00154666667" ixy="0" ixz="0" iyy="0.000666666667" iyz="0" izz="0.00173333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/gripper_palm.dae"/></geometry>
      <material name="gripper_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.06"/></geometry>
    </collision>
  </link>
  <joint name="gripper_palm_joint" type="fixed">
    <parent link="arm_link_7"/>
    <child link="gripper_palm"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="gripper_finger_left">
    <inertial>
      <origin xyz="0 0.0075 0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.625e-05" ixy="0" ixz="0" iyy="7.3e-05" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/finger.stl"/></geometry>
      <material name="finger_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0.0075 0.04" rpy="0 0 0"/>
      <geometry><box size="0.03 0.015 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_finger_left_joint" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_left"/>
    <origin xyz="0 0.015 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
    <dynamics damping="5" friction="0"/>
  </joint>
  <link name="gripper_finger_right">
    <inertial>
      <origin xyz="0 0.0075 0.04" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.625e-05" ixy="0" ixz="0" iyy="7.3e-05" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/finger.stl"/></geometry>
      <material name="finger_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0.0075 0.04" rpy="0 0 0"/>
      <geometry><box size="0.03 0.015 0.08"/></geometry>
    </collision>
  </link>
  <joint name="gripper_finger_right_joint" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_right"/>
    <origin xyz="0 -0.015 0.06" rpy="0 0 3.14159265"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
    <dynamics damping="5" friction="0"/>
  </joint>
  <link name="hand_led">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="led_red"/>
    </visual>
  </link>
  <joint name="hand_led_joint" type="fixed">
    <parent link="gripper_palm"/>
    <child link="hand_led"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="head_post">
    <inertial>
      <origin xyz="0 0 0.685" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.9422" ixy="0" ixz="0" iyy="0.9422" iyz="0" izz="0.0075"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/head_post.obj"/></geometry>
      <material name="post_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.685" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="1.37"/></geometry>
    </collision>
  </link>
  <joint name="head_post_joint" type="fixed">
    <parent link="world"/>
    <child link="head_post"/>
    <origin xyz="1 1 0" rpy="0 0 -2.26892803"/>
  </joint>
  <link name="ptu_base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00108333333" ixy="0" ixz="0" iyy="0.00108333333" iyz="0" izz="0.00138666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/ptu_base.obj"/></geometry>
      <material name="ptu_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
    </collision>
  </link>
  <joint name="ptu_base_joint" type="fixed">
    <parent link="head_post"/>
    <child link="ptu_base_link"/>
    <origin xyz="0 0 1.37" rpy="0 0 0"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="-0.01 0 0.066" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00281165" ixy="0" ixz="0" iyy="0.0011162" iyz="0" izz="0.00218545"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/ptu_pan.obj"/></geometry>
      <material name="ptu_black"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.025"/></geometry>
    </collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="ptu_base_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705973" upper="2.96705973" effort="8" velocity="2"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="-0.04 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00354166667" ixy="0" ixz="0" iyy="0.00106666667" iyz="0" izz="0.00354166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../meshes/camera_bar.dae"/></geometry>
      <material name="camera_body"/>
    </visual>
    <collision>
      <origin xyz="-0.04 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.19 0.08"/></geometry>
    </collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.04719755" upper="1.04719755" effort="6" velocity="2"/>
    <dynamics damping="0.3" friction="0"/>
  </joint>
  <link name="camera_optical_frame"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079633 0 -1.57079633"/>
  </joint>
  <link name="camera_left_optical_frame"/>
  <joint name="camera_left_optical_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="camera_left_optical_frame"/>
    <origin xyz="0 0.06 0" rpy="-1.57079633 0 -1.57079633"/>
  </joint>
  <link name="camera_right_optical_frame"/>
  <joint name="camera_right_optical_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="camera_right_optical_frame"/>
    <origin xyz="0 -0.06 0" rpy="-1.57079633 0 -1.57079633"/>
  </joint>
</robot>
