<!-- expect: 17:3: error: joint 'arm_joint' (coordinate arm_joint) and joint 'arm/joint' (coordinate arm_joint) both become the name 'arm_joint' in the model file; rename one of them in the URDF -->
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
  <joint name="arm/joint" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
  <joint name="arm_joint" type="continuous">
    <parent link="arm"/>
    <child link="forearm"/>
  </joint>
</robot>
