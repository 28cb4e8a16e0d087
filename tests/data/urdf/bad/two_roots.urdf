<!-- expect: 10:3: error: two root links, 'base' (line 3) and 'stray': no joint has 'stray' as its child, and a URDF robot is one tree -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="stray"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
