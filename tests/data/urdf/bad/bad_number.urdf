<!-- expect: 4:3: error: urdfdom: Inertial: mass [1.O] is not a float; Could not parse inertial element for Link [arm] -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.O"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
