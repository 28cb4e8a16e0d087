<!-- expect: 11:5: error: joint 'j1': parent link 'bsae' is not a link of this robot -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="bsae"/>
    <child link="arm"/>
  </joint>
</robot>
