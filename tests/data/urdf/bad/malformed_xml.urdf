<!-- expect: 7:3: error: malformed XML: closing tag </link> does not match <inertial> (line 5) -->
<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
  </link>
</robot>
