<!-- expect: 2:1: error: not a URDF file: the document element is <sdf>, not <robot> -->
<sdf version="1.6">
  <model name="r"/>
</sdf>
