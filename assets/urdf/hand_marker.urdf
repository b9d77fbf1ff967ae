<?xml version="1.0"?>
<!-- A hand marker for a robot that has none: an LED-like red sphere, 12 mm in radius as
     eyehand's own hand LED, its centre at the root link's origin. A rig file attaches it to
     a link of its robot (attach: NAME: {model: ../urdf/hand_marker.urdf, parent: LINK, xyz});
     its material's name starts with "led", so the renderer draws it emissive. No collision:
     it is a mark, not a body. SI units. -->
<robot name="eyehand_hand_marker">
  <material name="led_red"><color rgba="1 0 0 1"/></material>
  <link name="hand_marker">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.88e-07" ixy="0" ixz="0" iyy="2.88e-07" iyz="0" izz="2.88e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name="led_red"/>
    </visual>
  </link>
</robot>
