<!-- expect: 6:7: error: link 'arm' has mass -1.0: a mass must not be negative -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="-1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
