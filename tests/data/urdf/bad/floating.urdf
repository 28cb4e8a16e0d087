<!-- expect: 10:3: error: joint 'free' is floating: a floating base (6 coordinates) is not supported; the root link is always welded to the world -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="free" type="floating">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
