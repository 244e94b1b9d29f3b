<?xml version="1.0"?>
<!-- A floating joint on the only path from root to tip. -->
<robot name="bad">
  <link name="world"/>
  <link name="body"/>
  <joint name="free_flyer" type="floating">
    <parent link="world"/>
    <child link="body"/>
  </joint>
</robot>
