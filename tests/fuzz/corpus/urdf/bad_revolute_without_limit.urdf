<?xml version="1.0"?>
<robot name="bad_revolute_without_limit">
  <link name="base"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper_arm"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/><axis xyz="0 1 0"/></joint>
</robot>
