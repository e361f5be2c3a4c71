<?xml version="1.0"?>
<!-- A non-Panda chain for the conversion tests: a fixed joint before the first movable one,
     one between movable ones, one after; axes not along z; a limited continuous joint; a
     prismatic joint off the base -> tip chain. Test twin: tests/test_kinematics.cpp. -->
<robot name="twisted_chain">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l2b"/>
  <link name="l3"/>
  <link name="tip"/>
  <link name="side"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0.05 0.2" rpy="0 0 0.5"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="10"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.3 0 0" rpy="-0.7 0.4 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-3" upper="3" velocity="2.5" effort="10"/>
  </joint>
  <joint name="elbow_offset" type="fixed">
    <parent link="l2"/>
    <child link="l2b"/>
    <origin xyz="0 0.25 -0.1" rpy="1.2 0 -0.3"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2b"/>
    <child link="l3"/>
    <origin xyz="0.1 0.1 0.1" rpy="0.3 -0.2 0.1"/>
    <axis xyz="1 1 1"/>
    <limit lower="-1.5" upper="0.5" velocity="3.5" effort="10"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="l3"/>
    <child link="tip"/>
    <origin xyz="0.05 0 0.15" rpy="0 0.5 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="l1"/>
    <child link="side"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.1" velocity="1" effort="10"/>
  </joint>
</robot>
