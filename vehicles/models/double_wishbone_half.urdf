<?xml version="1.0"?>
<!-- Half-car double-wishbone model, roll plane, of the thesis Ch. 8.1 / App. F.1 (spec M8).
     ISO 8855 axes (X forward, Y left, Z up). The listing (x down, y lateral, z longitudinal) maps
     as X = z, Y = y, Z = -x, taking F.2's labels (+y = left, index 1 = right side, y < 0;
     FLAG F2, docs/conventions.md). Points are F.1's, relative to the sprung-mass CG Q, which is
     0.35 m above the ground (the tyre contact T is at listing x = 0.35).
     Sprung mass: planar joint (lateral Y, vertical Z, roll about +X = ISO roll, zpsi). Per side i:
     massless upper wishbone 'upper_i' pinned at B_i, massless lower wishbone 'lower_i' pinned at
     A_i, upright 'upright_i' (mass mu_i, inertia Iu_i, cm at the wheel centre P_i) pinned to the
     upper wishbone at C_i. The four-bar closes at D_i by two no-movement loops (world Y and Z),
     with the wishbone angles dependent as in F.1. Sharp struts R_i-S_i, vertical tyre springs at
     T_i (the contact scrubs sideways freely). No gravity.
     Tyre stiffness: the listing's 500e3 N/m is the default; the text's 250e3 N/m is the
     parameter set 'text_tyres' (FLAG F14, docs/decisions.md). -->
<robot name="double_wishbone_half" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Half-car double-wishbone model, roll plane (thesis Ch. 8.1, App. F.1)</vsim:description>
  <vsim:parameter name="ms" value="625" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Ipsi" value="170" unit="kg*m^2" min="0" doc="sprung-mass roll inertia"/>
  <vsim:parameter name="m1" value="50" unit="kg" min="0" doc="right unsprung (upright) mass"/>
  <vsim:parameter name="m2" value="50" unit="kg" min="0" doc="left unsprung (upright) mass"/>
  <vsim:parameter name="I1" value="0.1" unit="kg*m^2" min="0" doc="right upright inertia"/>
  <vsim:parameter name="I2" value="0.1" unit="kg*m^2" min="0" doc="left upright inertia"/>
  <vsim:parameter name="k1" value="4000" unit="N/m" min="0" doc="right strut stiffness"/>
  <vsim:parameter name="k2" value="4000" unit="N/m" min="0" doc="left strut stiffness"/>
  <vsim:parameter name="c1" value="1000" unit="N*s/m" min="0" doc="right strut damping"/>
  <vsim:parameter name="c2" value="1000" unit="N*s/m" min="0" doc="left strut damping"/>
  <vsim:parameter name="kt1" value="500e3" unit="N/m" min="0" doc="right tyre stiffness (listing F.1)"/>
  <vsim:parameter name="kt2" value="500e3" unit="N/m" min="0" doc="left tyre stiffness (listing F.1)"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.707" min="0" doc="actuator damping ratio"/>

  <vsim:parameter_set name="text_tyres" doc="Ch. 8.1 text: kt = 250e3 N/m per side (FLAG F14)">
    <vsim:set name="kt1" value="250e3"/><vsim:set name="kt2" value="250e3"/>
  </vsim:parameter_set>

  <vsim:parameter name="r" value="0.15" unit="m" min="0" doc="wheel radius, drawn only: the wheel centre P_i is 0.15 m above the tyre spring point T_i"/>

  <link name="world"/>
  <link name="body">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Ipsi}" ixy="0" ixz="0" iyy="${Ipsi}" iyz="0" izz="${Ipsi}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         4.2 m long with this axle as its front axle, 2.3 m wide, its sills 0.15 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="-1.3 0 -0.36"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="4.2 2.3 1.1"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <!-- body.t1: lateral Y, body.t2: vertical Z, body.r: roll about +X. -->
  <joint name="body" type="planar">
    <parent link="world"/><child link="body"/>
    <origin xyz="0 0 0.35"/><axis xyz="1 0 0"/>
  </joint>
  <link name="upper1"/>
  <link name="lower1"/>
  <link name="upright1">
    <inertial><origin xyz="0 -0.1 -0.05"/><mass value="${m1}"/>
      <inertia ixx="${I1}" ixy="0" ixz="0" iyy="${I1}" iyz="0" izz="${I1}"/></inertial>
  </link>
  <joint name="upper1" type="continuous">
    <parent link="body"/><child link="upper1"/>
    <origin xyz="0 -0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower1" type="continuous">
    <parent link="body"/><child link="lower1"/>
    <origin xyz="0 -1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright1" type="continuous">
    <parent link="upper1"/><child link="upright1"/>
    <origin xyz="0 -0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>
  <link name="upper2"/>
  <link name="lower2"/>
  <link name="upright2">
    <inertial><origin xyz="0 0.1 -0.05"/><mass value="${m2}"/>
      <inertia ixx="${I2}" ixy="0" ixz="0" iyy="${I2}" iyz="0" izz="${I2}"/></inertial>
  </link>
  <joint name="upper2" type="continuous">
    <parent link="body"/><child link="upper2"/>
    <origin xyz="0 0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower2" type="continuous">
    <parent link="body"/><child link="lower2"/>
    <origin xyz="0 1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright2" type="continuous">
    <parent link="upper2"/><child link="upright2"/>
    <origin xyz="0 0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>

  <vsim:point name="Q" link="body" xyz="0 0 0"/>
  <vsim:input name="Fs" unit="N" doc="vertical load at Q, up positive (listing FFs is down positive)"/>
  <vsim:input name="Fpsi" unit="N*m" doc="roll moment on the body about +X (listing FFp)"/>
  <vsim:input name="zr1" unit="m" doc="road height under the right tyre"/>
  <vsim:input name="zr2" unit="m" doc="road height under the left tyre"/>
  <vsim:input name="u1" unit="m" doc="right actuator command (extension)"/>
  <vsim:input name="u2" unit="m" doc="left actuator command (extension)"/>
  <vsim:point name="R1" link="body" xyz="0 -1.04 0.25"/>
  <vsim:point name="S1" link="upright1" xyz="0 0 -0.05"/>
  <vsim:point name="P1" link="upright1" xyz="0 -0.1 -0.05"/>
  <vsim:point name="T1" link="upright1" xyz="0 -0.1 -0.2"/>
  <vsim:point name="D1_upright" link="upright1" xyz="0 0 -0.1"/>
  <vsim:point name="D1_lower" link="lower1" xyz="0 -0.4 0"/>
  <vsim:point name="R2" link="body" xyz="0 1.04 0.25"/>
  <vsim:point name="S2" link="upright2" xyz="0 0 -0.05"/>
  <vsim:point name="P2" link="upright2" xyz="0 0.1 -0.05"/>
  <vsim:point name="T2" link="upright2" xyz="0 0.1 -0.2"/>
  <vsim:point name="D2_upright" link="upright2" xyz="0 0 -0.1"/>
  <vsim:point name="D2_lower" link="lower2" xyz="0 0.4 0"/>

  <vsim:loop name="loop1_y" point1="D1_lower" point2="D1_upright" direction="0 1 0" dependent="upper1 lower1"/>
  <vsim:loop name="loop1_z" point1="D1_lower" point2="D1_upright" direction="0 0 1" dependent="upper1 lower1"/>
  <vsim:strut name="strut1" point1="S1" point2="R1" stiffness="${k1}" damping="${c1}"
              actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre1" point="T1" direction="0 0 1" stiffness="${kt1}" road="zr1"/>
  <vsim:loop name="loop2_y" point1="D2_lower" point2="D2_upright" direction="0 1 0" dependent="upper2 lower2"/>
  <vsim:loop name="loop2_z" point1="D2_lower" point2="D2_upright" direction="0 0 1" dependent="upper2 lower2"/>
  <vsim:strut name="strut2" point1="S2" point2="R2" stiffness="${k2}" damping="${c2}"
              actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre2" point="T2" direction="0 0 1" stiffness="${kt2}" road="zr2"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="roll_load" link="body" axis="1 0 0" input="Fpsi"/>

  <vsim:output name="zs" type="joint_position" joint="body.t2" unit="m"/>
  <vsim:output name="zpsi" type="joint_position" joint="body.r" unit="rad"/>
  <vsim:output name="ys" type="joint_position" joint="body.t1" unit="m"/>
  <vsim:output name="zu1" type="point_position" point="P1" direction="0 0 1" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="Fr1" type="element" element="tyre1" quantity="force" unit="N"/>
  <vsim:output name="zu1_ddot" type="point_acceleration" point="P1" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zu2" type="point_position" point="P2" direction="0 0 1" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="Fr2" type="element" element="tyre2" quantity="force" unit="N"/>
  <vsim:output name="zu2_ddot" type="point_acceleration" point="P2" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="body.t2" unit="m/s^2"/>
  <vsim:output name="zpsi_ddot" type="joint_acceleration" joint="body.r" unit="rad/s^2"/>
</robot>
