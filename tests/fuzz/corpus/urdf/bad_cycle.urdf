<?xml version="1.0"?>
<robot name="bad_cycle">
  <link name="base"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="wrap_around" type="fixed"><parent link="forearm"/><child link="upper_arm"/></joint>
</robot>
