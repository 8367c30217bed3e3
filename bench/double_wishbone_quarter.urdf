<?xml version="1.0"?>
<!-- Benchmark model: a double-wishbone quarter car, one side (index 1, Y < 0) of the roll-plane
     double wishbone of spec M8 (thesis Ch. 8.1, App. F.1), with the same points, masses and
     strut/tyre parameters as vehicles/models/double_wishbone_half.urdf (ISO axes, listing
     (x, y) -> (Y, Z) = (y, -x); Q 0.35 m above the ground).
     Differences from M8: the body is on a vertical slide only (no lateral motion, no roll), and it
     carries half of M8's sprung mass, ms = 625 / 2 = 312.5 kg (one wheel of the half car).
     The strut is passive (no Sharp actuator); the inputs are the road zr and a vertical load Fs
     at Q. No gravity (as M8): the nominal configuration is the equilibrium.
     Mechanism: massless upper wishbone pinned to the body at B, massless lower wishbone pinned at
     A, upright (mass mu, inertia Iu, cm at the wheel centre P) pinned to the upper wishbone at C;
     the four-bar closes at D by two no-movement loops (world Y and Z). 4 coordinates, 2 position
     constraints, 2 degrees of freedom. The hand-coded IDA baseline of the same mechanism is
     bench/handcoded_dw_quarter.cpp. -->
<robot name="double_wishbone_quarter" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Double-wishbone quarter car (one side of spec M8) on a vertical slide: benchmark model</vsim:description>
  <vsim:parameter name="ms" value="312.5" unit="kg" min="0" doc="sprung mass (half of M8's 625 kg)"/>
  <vsim:parameter name="mu" value="50" unit="kg" min="0" doc="unsprung (upright) mass"/>
  <vsim:parameter name="Iu" value="0.1" unit="kg*m^2" min="0" doc="upright inertia about X"/>
  <vsim:parameter name="k" value="4000" unit="N/m" min="0" doc="strut stiffness"/>
  <vsim:parameter name="c" value="1000" unit="N*s/m" min="0" doc="strut damping"/>
  <vsim:parameter name="kt" value="500e3" unit="N/m" min="0" doc="tyre stiffness (listing F.1)"/>

  <link name="world"/>
  <link name="body">
    <inertial><mass value="${ms}"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="zs" type="prismatic">
    <parent link="world"/><child link="body"/>
    <origin xyz="0 0 0.35"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <link name="upper"/>
  <link name="lower"/>
  <link name="upright">
    <inertial><origin xyz="0 -0.1 -0.05"/><mass value="${mu}"/>
      <inertia ixx="${Iu}" ixy="0" ixz="0" iyy="${Iu}" iyz="0" izz="${Iu}"/></inertial>
  </link>
  <joint name="upper" type="continuous">
    <parent link="body"/><child link="upper"/>
    <origin xyz="0 -0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower" type="continuous">
    <parent link="body"/><child link="lower"/>
    <origin xyz="0 -1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright" type="continuous">
    <parent link="upper"/><child link="upright"/>
    <origin xyz="0 -0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>

  <vsim:point name="Q" link="body" xyz="0 0 0"/>
  <vsim:input name="Fs" unit="N" doc="vertical load at Q, up positive"/>
  <vsim:input name="zr" unit="m" doc="road height under the tyre"/>
  <vsim:point name="R" link="body" xyz="0 -1.04 0.25"/>
  <vsim:point name="S" link="upright" xyz="0 0 -0.05"/>
  <vsim:point name="P" link="upright" xyz="0 -0.1 -0.05"/>
  <vsim:point name="T" link="upright" xyz="0 -0.1 -0.2"/>
  <vsim:point name="D_upright" link="upright" xyz="0 0 -0.1"/>
  <vsim:point name="D_lower" link="lower" xyz="0 -0.4 0"/>

  <vsim:loop name="loop_y" point1="D_lower" point2="D_upright" direction="0 1 0" dependent="upper lower"/>
  <vsim:loop name="loop_z" point1="D_lower" point2="D_upright" direction="0 0 1" dependent="upper lower"/>
  <vsim:strut name="strut" point1="S" point2="R" stiffness="${k}" damping="${c}"/>
  <vsim:spring name="tyre" point="T" direction="0 0 1" stiffness="${kt}" road="zr"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>

  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="zu" type="point_position" point="P" direction="0 0 1" unit="m"/>
  <vsim:output name="yu" type="point_position" point="P" direction="0 1 0" unit="m"/>
  <vsim:output name="D" type="element" element="strut" quantity="deflection" unit="m"/>
  <vsim:output name="Fr" type="element" element="tyre" quantity="force" unit="N"/>
</robot>
