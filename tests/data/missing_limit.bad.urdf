<?xml version="1.0"?>
<!-- a revolute joint without <limit>: urdfdom itself refuses it -->
<robot name="missing_limit">
  <link name="base"/>
  <link name="l1"/>
  <joint name="j_nolimit" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
