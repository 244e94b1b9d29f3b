<?xml version="1.0"?>
<!-- The document ends in the middle of an element. -->
<robot name="truncated">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
