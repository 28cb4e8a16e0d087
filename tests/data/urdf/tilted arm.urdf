<!-- A root named world, welded to the arm's base by a fixed joint that tilts it: gravity
     must act along the world's -z, not the base's (a file name with a space, no robot name). -->
<robot name="">
  <link name="world"/>
  <joint name="weld" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 1" rpy="1.2 0 0"/>
  </joint>
  <link name="base"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
  </link>
</robot>
