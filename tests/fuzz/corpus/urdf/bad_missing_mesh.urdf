<?xml version="1.0"?>
<robot name="bad_missing_mesh">
  <link name="base"/>
  <link name="upper_arm">
    <visual><geometry><mesh filename="meshes/does_not_exist.stl"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper_arm"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>
