<?xml version="1.0"?>
<robot name="bad_malformed_xml">
  <link name="base"/>
  <link name="upper_arm">
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper_arm"/>
</robot>
