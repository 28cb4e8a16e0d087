<!-- expect: 10:3: error: urdfdom: Joint [j1] has no known type [hinge]; joint xml is not initialized correctly -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="hinge">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
