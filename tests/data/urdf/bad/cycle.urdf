<!-- expect: 13:3: error: the joints 'j1', 'j2' form a cycle; a URDF robot is a tree -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="forearm"/>
    <child link="arm"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="arm"/>
    <child link="forearm"/>
  </joint>
</robot>
