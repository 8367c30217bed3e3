<?xml version="1.0"?>
<!-- Half-car trailing-arm model of the thesis, Ch. 3 / App. B.3 / Ch. 9 / App. G.1 (spec M7).
     Pitch plane. ISO 8855 axes: X forward, Y left, Z up; the AutoSim listing (x down, y forward,
     z right) maps as X = y, Y = -z, Z = -x (docs/conventions.md). All geometry points are
     parameters in ISO (X, Z) relative to the sprung-mass CG Q, which is h above the ground.
     Bodies: sprung mass (planar joint: forward x, vertical z, pitch phi3 about -Y so that
     phi3 > 0 is nose up, as the listing's rq(smass)); massless arms 'lead' (pivot A, forward to
     C1) and 'tail' (pivot B, back to C2) on pins about -Y; wheels (discs m_i, I_i, r_i) on pins
     at C1, C2 about -Y (forward rolling is a negative spin, as in the listing).
     Tyres: the "virtual road" of Ex. 3.1 - rolling without slip (vsim:rolling) plus a vertical
     spring kt_i at the wheel centre to the road height zr_i.
     Wheel torques T1, T2 act about -Y on the wheels (listing sign: negative drives forward).
     Their reaction goes to the body (inboard brakes, all driving) or to the arm (outboard
     brakes), per wheel: parameter outboard1/outboard2 = 0 (body) or 1 (arm). Each wheel has
     two moment elements driven by the same input, with gains 1-outboard_i and outboard_i.
     No gravity (as all the listings). -->
<robot name="trailing_arm" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Half-car trailing-arm model with rolling wheels (thesis Ch. 3, Ch. 9, App. B.3, G.1)</vsim:description>

  <vsim:parameter name="ms" value="1600" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Is" value="1000" unit="kg*m^2" min="0" doc="sprung-mass pitch inertia"/>
  <vsim:parameter name="m1" value="100" unit="kg" min="0" doc="front wheel mass"/>
  <vsim:parameter name="m2" value="100" unit="kg" min="0" doc="rear wheel mass"/>
  <vsim:parameter name="I1" value="1" unit="kg*m^2" min="0" doc="front wheel spin inertia"/>
  <vsim:parameter name="I2" value="1" unit="kg*m^2" min="0" doc="rear wheel spin inertia"/>
  <vsim:parameter name="r1" value="0.15" unit="m" min="0" doc="front wheel radius"/>
  <vsim:parameter name="r2" value="0.15" unit="m" min="0" doc="rear wheel radius"/>
  <vsim:parameter name="h" value="0.5" unit="m" min="0" doc="CG height above ground"/>
  <vsim:parameter name="k1" value="40e3" unit="N/m" min="0" doc="front strut stiffness"/>
  <vsim:parameter name="k2" value="40e3" unit="N/m" min="0" doc="rear strut stiffness"/>
  <vsim:parameter name="c1" value="10e3" unit="N*s/m" min="0" doc="front strut damping"/>
  <vsim:parameter name="c2" value="10e3" unit="N*s/m" min="0" doc="rear strut damping"/>
  <vsim:parameter name="kt1" value="500e3" unit="N/m" min="0" doc="front virtual-road tyre stiffness"/>
  <vsim:parameter name="kt2" value="500e3" unit="N/m" min="0" doc="rear virtual-road tyre stiffness"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.7071" min="0" doc="actuator damping ratio"/>
  <vsim:parameter name="outboard1" value="0" min="0" max="1" doc="front torque reaction: 0 on the body (inboard), 1 on the arm (outboard)"/>
  <vsim:parameter name="outboard2" value="0" min="0" max="1" doc="rear torque reaction: 0 on the body (inboard), 1 on the arm (outboard)"/>
  <vsim:parameter name="A_x" value="0.6126" unit="m" doc="front arm pivot (on the body), forward of Q"/>
  <vsim:parameter name="A_z" value="-0.15" unit="m" doc="front arm pivot (on the body), above Q"/>
  <vsim:parameter name="B_x" value="-1.0008" unit="m" doc="rear arm pivot (on the body), forward of Q"/>
  <vsim:parameter name="B_z" value="-0.15" unit="m" doc="rear arm pivot (on the body), above Q"/>
  <vsim:parameter name="C1_x" value="1.3" unit="m" doc="front wheel centre, forward of Q"/>
  <vsim:parameter name="C1_z" value="-0.35" unit="m" doc="front wheel centre, above Q"/>
  <vsim:parameter name="C2_x" value="-1.3" unit="m" doc="rear wheel centre, forward of Q"/>
  <vsim:parameter name="C2_z" value="-0.35" unit="m" doc="rear wheel centre, above Q"/>
  <vsim:parameter name="D_x" value="1.3" unit="m" doc="front strut top (on the body), forward of Q"/>
  <vsim:parameter name="D_z" value="-0.1" unit="m" doc="front strut top (on the body), above Q"/>
  <vsim:parameter name="E_x" value="-1.3" unit="m" doc="rear strut top (on the body), forward of Q"/>
  <vsim:parameter name="E_z" value="-0.1" unit="m" doc="rear strut top (on the body), above Q"/>
  <vsim:parameter name="G_x" value="1.3" unit="m" doc="front strut bottom (on the front arm), forward of Q"/>
  <vsim:parameter name="G_z" value="-0.35" unit="m" doc="front strut bottom (on the front arm), above Q"/>
  <vsim:parameter name="H_x" value="-1.3" unit="m" doc="rear strut bottom (on the rear arm), forward of Q"/>
  <vsim:parameter name="H_z" value="-0.35" unit="m" doc="rear strut bottom (on the rear arm), above Q"/>

  <vsim:parameter_set name="example_3_1" doc="Ex. 3.1 (Fig. 3.2 dashed): A = (0.15, 0.5), B = (0.15, -0.5) in listing coordinates">
    <vsim:set name="A_x" value="0.5"/><vsim:set name="A_z" value="-0.15"/>
    <vsim:set name="B_x" value="-0.5"/><vsim:set name="B_z" value="-0.15"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="example_3_1_long" doc="Ex. 3.1 alternative run (Fig. 3.2 dash-dotted): A = (0.15, 0.8), B = (0.15, -0.8)">
    <vsim:set name="A_x" value="0.8"/><vsim:set name="A_z" value="-0.15"/>
    <vsim:set name="B_x" value="-0.8"/><vsim:set name="B_z" value="-0.15"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="passivity_soft" doc="Ch. 3.5 passivity networks, soft struts, A = (0.1322, 0.5302), B = (0.2590, -0.5052)">
    <vsim:set name="k1" value="4e3"/><vsim:set name="k2" value="4e3"/>
    <vsim:set name="c1" value="1e3"/><vsim:set name="c2" value="1e3"/>
    <vsim:set name="A_x" value="0.5302"/><vsim:set name="A_z" value="-0.1322"/>
    <vsim:set name="B_x" value="-0.5052"/><vsim:set name="B_z" value="-0.2590"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="passivity_hard" doc="Ch. 3.5 passivity networks, hard struts, A and B as passivity_soft">
    <vsim:set name="k1" value="400e3"/><vsim:set name="k2" value="400e3"/>
    <vsim:set name="c1" value="100e3"/><vsim:set name="c2" value="100e3"/>
    <vsim:set name="A_x" value="0.5302"/><vsim:set name="A_z" value="-0.1322"/>
    <vsim:set name="B_x" value="-0.5052"/><vsim:set name="B_z" value="-0.2590"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="passivity_soft_outboard" doc="passivity_soft with outboard brakes (torque reactions on the arms, Fig. 3.8(a))">
    <vsim:set name="k1" value="4e3"/><vsim:set name="k2" value="4e3"/>
    <vsim:set name="c1" value="1e3"/><vsim:set name="c2" value="1e3"/>
    <vsim:set name="A_x" value="0.5302"/><vsim:set name="A_z" value="-0.1322"/>
    <vsim:set name="B_x" value="-0.5052"/><vsim:set name="B_z" value="-0.2590"/>
    <vsim:set name="outboard1" value="1"/><vsim:set name="outboard2" value="1"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="passivity_hard_outboard" doc="passivity_hard with outboard brakes (torque reactions on the arms, Fig. 3.8(a))">
    <vsim:set name="k1" value="400e3"/><vsim:set name="k2" value="400e3"/>
    <vsim:set name="c1" value="100e3"/><vsim:set name="c2" value="100e3"/>
    <vsim:set name="A_x" value="0.5302"/><vsim:set name="A_z" value="-0.1322"/>
    <vsim:set name="B_x" value="-0.5052"/><vsim:set name="B_z" value="-0.2590"/>
    <vsim:set name="outboard1" value="1"/><vsim:set name="outboard2" value="1"/>
  </vsim:parameter_set>

  <link name="world"/>
  <link name="body">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Is/2}" ixy="0" ixz="0" iyy="${Is}" iyz="0" izz="${Is/2}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         wheelbase plus 1.5 m long, 1.75 m wide, its sills 0.2 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="${(C1_x+C2_x)/2} 0 ${0.08-h}"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="${C1_x-C2_x+1.5} 1.75 1.2"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <link name="lead"/>
  <link name="tail"/>
  <link name="fwheel">
    <inertial><mass value="${m1}"/>
      <inertia ixx="${I1/2}" ixy="0" ixz="0" iyy="${I1}" iyz="0" izz="${I1/2}"/></inertial>
  </link>
  <link name="rwheel">
    <inertial><mass value="${m2}"/>
      <inertia ixx="${I2/2}" ixy="0" ixz="0" iyy="${I2}" iyz="0" izz="${I2/2}"/></inertial>
  </link>

  <!-- body.t1: forward X, body.t2: vertical Z, body.r: phi3 (nose up). -->
  <joint name="body" type="planar">
    <parent link="world"/><child link="body"/>
    <origin xyz="0 0 ${h}"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="lead_pin" type="continuous">
    <parent link="body"/><child link="lead"/>
    <origin xyz="${A_x} 0 ${A_z}"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="tail_pin" type="continuous">
    <parent link="body"/><child link="tail"/>
    <origin xyz="${B_x} 0 ${B_z}"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="spin1" type="continuous">
    <parent link="lead"/><child link="fwheel"/>
    <origin xyz="${C1_x-A_x} 0 ${C1_z-A_z}"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="spin2" type="continuous">
    <parent link="tail"/><child link="rwheel"/>
    <origin xyz="${C2_x-B_x} 0 ${C2_z-B_z}"/><axis xyz="0 -1 0"/>
  </joint>

  <vsim:point name="Q" link="body" xyz="0 0 0"/>
  <vsim:point name="D" link="body" xyz="${D_x} 0 ${D_z}"/>
  <vsim:point name="E" link="body" xyz="${E_x} 0 ${E_z}"/>
  <vsim:point name="G" link="lead" xyz="${G_x-A_x} 0 ${G_z-A_z}"/>
  <vsim:point name="H" link="tail" xyz="${H_x-B_x} 0 ${H_z-B_z}"/>
  <vsim:point name="C1" link="fwheel" xyz="0 0 0"/>
  <vsim:point name="C2" link="rwheel" xyz="0 0 0"/>

  <vsim:input name="Fs" unit="N" doc="vertical load at Q, up positive (the listing's FFs is down positive)"/>
  <vsim:input name="Ts" unit="N*m" doc="pitch moment on the body, nose up positive (listing TT3)"/>
  <vsim:input name="T1" unit="N*m" doc="front wheel torque, listing sign (negative drives forward)"/>
  <vsim:input name="T2" unit="N*m" doc="rear wheel torque, listing sign (negative drives forward)"/>
  <vsim:input name="zr1" unit="m" doc="virtual road height under the front wheel"/>
  <vsim:input name="zr2" unit="m" doc="virtual road height under the rear wheel"/>
  <vsim:input name="u1" unit="m" doc="front strut actuator command (extension)"/>
  <vsim:input name="u2" unit="m" doc="rear strut actuator command (extension)"/>

  <vsim:strut name="strut1" point1="G" point2="D" stiffness="${k1}" damping="${c1}"
              actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut2" point1="H" point2="E" stiffness="${k2}" damping="${c2}"
              actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre1" point="C1" direction="0 0 1" stiffness="${kt1}" road="zr1"/>
  <vsim:spring name="tyre2" point="C2" direction="0 0 1" stiffness="${kt2}" road="zr2"/>
  <vsim:rolling name="roll1" wheel_link="fwheel" centre_point="C1" radius="${r1}" forward="1 0 0" up="0 0 1"/>
  <vsim:rolling name="roll2" wheel_link="rwheel" centre_point="C2" radius="${r2}" forward="1 0 0" up="0 0 1"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="body" axis="0 -1 0" input="Ts"/>
  <vsim:moment name="T1_inboard" link="fwheel" reaction_link="body" axis="0 -1 0" input="T1" gain="${1-outboard1}"/>
  <vsim:moment name="T1_outboard" link="fwheel" reaction_link="lead" axis="0 -1 0" input="T1" gain="${outboard1}"/>
  <vsim:moment name="T2_inboard" link="rwheel" reaction_link="body" axis="0 -1 0" input="T2" gain="${1-outboard2}"/>
  <vsim:moment name="T2_outboard" link="rwheel" reaction_link="tail" axis="0 -1 0" input="T2" gain="${outboard2}"/>

  <vsim:output name="zs" type="joint_position" joint="body.t2" unit="m"/>
  <vsim:output name="phi3" type="joint_position" joint="body.r" unit="rad"/>
  <vsim:output name="x" type="joint_position" joint="body.t1" unit="m"/>
  <vsim:output name="v_forward" type="joint_velocity" joint="body.t1" unit="m/s"/>
  <vsim:output name="zu1" type="point_position" point="C1" direction="0 0 1" unit="m"/>
  <vsim:output name="zu2" type="point_position" point="C2" direction="0 0 1" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="phi1" type="joint_sum" joints="body.r lead_pin spin1" unit="rad"/>
  <vsim:output name="phi2" type="joint_sum" joints="body.r tail_pin spin2" unit="rad"/>
  <vsim:output name="phi4" type="joint_sum" joints="body.r lead_pin" unit="rad"/>
  <vsim:output name="phi5" type="joint_sum" joints="body.r tail_pin" unit="rad"/>
  <!-- Wheel rotations relative to the body carrying the torque reaction (passivity torque ports,
       analysis.md §2.4-2.5): relative to the arm (outboard) and to the body (driving, inboard). -->
  <vsim:output name="phi1_arm" type="joint_position" joint="spin1" unit="rad"/>
  <vsim:output name="phi2_arm" type="joint_position" joint="spin2" unit="rad"/>
  <vsim:output name="phi1_body" type="joint_sum" joints="lead_pin spin1" unit="rad"/>
  <vsim:output name="phi2_body" type="joint_sum" joints="tail_pin spin2" unit="rad"/>
  <vsim:output name="Fr1" type="element" element="tyre1" quantity="force" unit="N"/>
  <vsim:output name="Fr2" type="element" element="tyre2" quantity="force" unit="N"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="body.t2" unit="m/s^2"/>
  <vsim:output name="phi3_ddot" type="joint_acceleration" joint="body.r" unit="rad/s^2"/>
  <vsim:output name="x_ddot" type="joint_acceleration" joint="body.t1" unit="m/s^2"/>
  <vsim:output name="T1" type="input" input="T1" unit="N*m"/>
  <vsim:output name="T2" type="input" input="T2" unit="N*m"/>
</robot>
