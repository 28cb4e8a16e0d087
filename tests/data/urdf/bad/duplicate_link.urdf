<!-- expect: 10:3: error: two links named 'base' (the first at line 3) -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="base"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
