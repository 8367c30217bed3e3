<?xml version="1.0"?>
<!-- The worked example of docs/extending.md: a puck on a vertical slide, dropped from rest onto
     a bump stop (examples/extending/bump_stop.hpp). The stop engages 0.05 m below the start. -->
<robot name="bump_stop_drop" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:parameter name="m" value="2.0" unit="kg" doc="puck mass"/>
  <vsim:parameter name="k" value="2.0e4" unit="N/m" doc="bump stop stiffness"/>
  <link name="world"/>
  <link name="puck">
    <inertial><mass value="${m}"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="z" type="prismatic">
    <parent link="world"/><child link="puck"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <vsim:gravity xyz="0 0 -9.81"/>
  <vsim:point name="floor" link="world" xyz="0 0 -0.15"/>
  <vsim:point name="bottom" link="puck" xyz="0 0 0"/>
  <!-- doc: begin model -->
  <vsim:bump_stop name="stop" point1="floor" point2="bottom" stiffness="${k}" clearance="0.1"/>
  <!-- doc: end model -->
  <vsim:output name="stop_force" type="element" element="stop" quantity="force" unit="N"/>
</robot>
