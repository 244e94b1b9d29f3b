<?xml version="1.0"?>
<!-- A robot without links. -->
<robot name="bad">

</robot>
