<?xml version="1.0"?>
<!-- a revolute joint whose velocity limit is 0 -->
<robot name="zero_velocity">
  <link name="base"/>
  <link name="l1"/>
  <joint name="j_slow" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="0" effort="10"/>
  </joint>
</robot>
