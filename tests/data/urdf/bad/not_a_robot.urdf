<?xml version="1.0"?>
<!-- Well-formed XML, but an SDF model, not a URDF robot. -->
<sdf version="1.6">
  <model name="box"><link name="base"/></model>
</sdf>
