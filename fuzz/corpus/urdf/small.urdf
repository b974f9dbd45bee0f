<?xml version="1.0"?>
<robot name="small">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="mount"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="tool"/>
  <joint name="fix" type="fixed"><parent link="base"/><child link="mount"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963"/></joint>
  <joint name="j1" type="revolute"><parent link="mount"/><child link="upper"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0" rpy="1.5707963 0 0"/><axis xyz="0 1 1"/></joint>
  <joint name="flange" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0.1 0 0"/></joint>
</robot>
