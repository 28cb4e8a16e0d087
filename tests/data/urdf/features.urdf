<?xml version="1.0"?>
<!-- What real robot files hold, in one small robot: joints declared out of alphabetical order
     and before their links, a tilted world, continuous, prismatic (oblique axis), revolute and
     fixed joints, a rotated inertial frame, a massless link, a link named like a joint,
     negative zeros, 1.4E-20, unknown attributes, meshes that resolve nowhere, damping. -->
<robot name="test-bot 2" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="world"/>
  <joint name="/zeta" type="continuous">
    <origin xyz="-0 0.05 0.2" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="upper-arm"/>
    <axis xyz="0 0 2"/>
    <dynamics damping="0.5" friction="0.1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="10" k_velocity="2"/>
  </joint>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 -0.2 0.5" rpy="0.3 -0.2 0.1"/>
  </joint>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="3.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual><geometry><mesh filename="package://nowhere/base.dae"/></geometry></visual>
  </link>
  <link name="upper-arm">
    <inertial>
      <origin xyz="0.12 -0.01 0.03" rpy="0.4 0.5 -0.6"/>
      <mass value="1.7"/>
      <inertia ixx="0.011" ixy="-0.0012" ixz="1.4E-20" iyx="0" iyy="0.009" iyz="0.0007" izz="0.006"/>
    </inertial>
    <collision><geometry><mesh filename="package://nowhere/upper.stl"/></geometry></collision>
  </link>
  <joint name="/alpha" type="prismatic" extra="ignored">
    <origin xyz="0.3 0 -0.0" rpy="0 1.5707963267948966 0"/>
    <parent link="upper-arm"/>
    <child link="slider"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.1" upper="0.2" effort="10" velocity="1"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="beta" type="revolute">
    <origin xyz="0 0.04 0.1" rpy="-0.2 0 0"/>
    <parent link="slider"/>
    <child link="wrist"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2" upper="2" effort="5" velocity="3"/>
  </joint>
  <link name="wrist"/>
  <joint name="hand_weld" type="fixed">
    <origin xyz="0.07 0 0" rpy="0 0 0.25"/>
    <parent link="wrist"/>
    <child link="beta"/>
  </joint>
  <link name="beta">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
</robot>
