<?xml version="1.0"?>
<robot name="bad_child_of_two_joints">
  <link name="base"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper_arm"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="shortcut" type="fixed"><parent link="base"/><child link="forearm"/></joint>
</robot>
