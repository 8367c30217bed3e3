<?xml version="1.0"?>
<!-- A point mass on a vertical slider, for the event tests (tests/scenarios/test_events.cpp):
     gravity g, a vertical force Fs and a spring k to the "road" height zr (k = 0: free fall). -->
<robot name="events_drop" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:parameter name="m" value="2" unit="kg" min="0" doc="mass"/>
  <vsim:parameter name="g" value="9.81" unit="m/s^2" doc="gravity"/>
  <vsim:parameter name="k" value="0" unit="N/m" min="0" doc="spring to zr"/>
  <link name="world"/>
  <link name="mass">
    <inertial><mass value="${m}"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="z" type="prismatic">
    <parent link="world"/><child link="mass"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1e3" upper="1e3" effort="1e9" velocity="1e3"/>
  </joint>
  <vsim:point name="P" link="mass" xyz="0 0 0"/>
  <vsim:input name="Fs" unit="N" doc="vertical force, up positive"/>
  <vsim:input name="zr" unit="m" doc="spring anchor height"/>
  <vsim:gravity xyz="0 0 ${-g}"/>
  <vsim:line_force name="push" point="P" direction="0 0 1" input="Fs"/>
  <vsim:spring name="spring" point="P" direction="0 0 1" stiffness="${k}" road="zr"/>
  <vsim:output name="z" type="joint_position" joint="z" unit="m"/>
  <vsim:output name="z_dot" type="joint_velocity" joint="z" unit="m/s"/>
  <vsim:output name="z_ddot" type="joint_acceleration" joint="z" unit="m/s^2"/>
</robot>
