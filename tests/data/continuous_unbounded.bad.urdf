<?xml version="1.0"?>
<!-- a continuous joint without position limits -->
<robot name="continuous_unbounded">
  <link name="base"/>
  <link name="l1"/>
  <joint name="j_spin" type="continuous">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="3" effort="10"/>
  </joint>
</robot>
