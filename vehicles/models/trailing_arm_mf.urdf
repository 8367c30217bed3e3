<?xml version="1.0"?>
<!-- Trailing-arm half car with Magic Formula tyres (thesis Ch. 9, Fig. 9.2(d); spec tyres.md
     5.5). As trailing_arm.urdf, with these changes: each wheel has a Magic Formula tyre
     (mf1987, radius r_i, vertical spring kt_i at the wheel centre, lift-off) instead of rolling
     without slip; gravity is on and the strut and tyre preloads are chosen (preload="auto") so
     that the nominal configuration is the static equilibrium (FLAG T-b: the thesis does not say
     how the normal loads were obtained; with gravity and matching preloads, as in E.1, the
     tyres carry the static loads and the dynamics about nominal are those of the gravity-free
     model). The rest of this comment describes the shared structure.
     Half-car trailing-arm model of the thesis, Ch. 3 / App. B.3 / Ch. 9 / App. G.1 (spec M7).
     Pitch plane. ISO 8855 axes: X forward, Y left, Z up; the AutoSim listing (x down, y forward,
     z right) maps as X = y, Y = -z, Z = -x (docs/conventions.md). All geometry points are
     parameters in ISO (X, Z) relative to the sprung-mass CG Q, which is h above the ground.
     Bodies: sprung mass (planar joint: forward x, vertical z, pitch phi3 about -Y so that
     phi3 > 0 is nose up, as the listing's rq(smass)); massless arms 'lead' (pivot A, forward to
     C1) and 'tail' (pivot B, back to C2) on pins about -Y; wheels (discs m_i, I_i, r_i) on pins
     at C1, C2 about -Y (forward rolling is a negative spin, as in the listing).
     Tyres: the "virtual road" of Ex. 3.1 - rolling without slip (vsim:rolling) plus a vertical
     spring kt_i at the wheel centre to the road height zr_i.
     Wheel torques: parameter outboard1/outboard2 = 0 puts the brake reaction on the body
     (inboard), 1 on the arm (outboard); drive reactions are always on the body.
     Wheel torque elements torque1, torque2 (vsim:wheel_torque) take ISO-signed inputs instead:
     drive1, drive2 (positive drives forward, reaction on the body) and brake1, brake2 (brake
     magnitudes that oppose the wheel's spin and fade to zero at rest; reaction on the body,
     or on the arm for outboard_i = 1). T_listing = -torque_i.
     No gravity (as all the listings). -->
<robot name="trailing_arm_mf" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Half-car trailing-arm model with Magic Formula tyres, gravity and preloads (thesis Ch. 9, Fig. 9.2(d))</vsim:description>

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
  <vsim:parameter name="g" value="9.81" unit="m/s^2" min="0" doc="gravitational acceleration (for the tyre loads)"/>
  <vsim:parameter name="low_speed" value="1" unit="m/s" min="0" doc="speed below which the tyres add low-speed slip damping"/>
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

  <!-- Anti-squat / anti-dive designs (spec analysis.md section 3, Ex. 3.2 and Ch. 3.5), computed by
       hand from (3.4), (3.6), (3.8), (3.10), (3.11) with ms 1600, m_i 100, I_i 1, r 0.15, h 0.5,
       L 2.6: Mx = 1800, My = 324.359, p = 0.674897 (T1/T2 = 2), q = 0.4 (F1/F2 = 4/6).
       ISO A = (C1_x - y1,0, x1,0 - h), B = (C2_x + y2,0, x2,0 - h). The anti-squat design is the
       Ch. 9 default geometry and the l = 0.8 anti-dive design the Ch. 3.5 passivity geometry. -->
  <vsim:parameter_set name="fig3_5_anti_squat" doc="Fig. 3.5 design (1): anti-squat, x1,0 = x2,0 = 0.35 (= the Ch. 9 geometry)">
    <vsim:set name="A_x" value="0.6126"/><vsim:set name="A_z" value="-0.15"/>
    <vsim:set name="B_x" value="-1.0008"/><vsim:set name="B_z" value="-0.15"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_5_anti_dive" doc="Fig. 3.5 design (2): anti-dive with outboard brakes, x1,0 = x2,0 = 0.35">
    <vsim:set name="A_x" value="0.5642"/><vsim:set name="A_z" value="-0.15"/>
    <vsim:set name="B_x" value="-0.1757"/><vsim:set name="B_z" value="-0.15"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_5_combined" doc="Fig. 3.5 design (3): anti-squat and outboard anti-dive together (B below ground: physically absurd, as the thesis says)">
    <vsim:set name="A_x" value="0.5035"/><vsim:set name="A_z" value="-0.1183"/>
    <vsim:set name="B_x" value="-1.8099"/><vsim:set name="B_z" value="-0.6909"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_7_anti_squat_04" doc="Fig. 3.7 design (1): anti-squat, arms l4 = l5 = 0.4 (phi4 73.78 deg, phi5 56.24 deg)">
    <vsim:set name="A_x" value="0.9159"/><vsim:set name="A_z" value="-0.2383"/>
    <vsim:set name="B_x" value="-0.9675"/><vsim:set name="B_z" value="-0.1277"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_7_anti_dive_04" doc="Fig. 3.7 design (2): outboard anti-dive, l4 = l5 = 0.4 (phi4 86.57 deg, phi5 95.80 deg)">
    <vsim:set name="A_x" value="0.9007"/><vsim:set name="A_z" value="-0.3261"/>
    <vsim:set name="B_x" value="-0.9020"/><vsim:set name="B_z" value="-0.3904"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_7_anti_dive_06" doc="Fig. 3.7 design (3): outboard anti-dive, l4 = l5 = 0.6 (phi4 78.23 deg, phi5 87.49 deg)">
    <vsim:set name="A_x" value="0.7126"/><vsim:set name="A_z" value="-0.2276"/>
    <vsim:set name="B_x" value="-0.7006"/><vsim:set name="B_z" value="-0.3237"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="fig3_7_anti_dive_08" doc="Fig. 3.7 design (4): outboard anti-dive, l4 = l5 = 0.8 (phi4 74.20 deg, phi5 83.47 deg; = the Ch. 3.5 passivity geometry)">
    <vsim:set name="A_x" value="0.5302"/><vsim:set name="A_z" value="-0.1322"/>
    <vsim:set name="B_x" value="-0.5052"/><vsim:set name="B_z" value="-0.2590"/>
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
  <vsim:input name="drive1" unit="N*m" doc="front drive torque, positive forward (reaction on the body)"/>
  <vsim:input name="drive2" unit="N*m" doc="rear drive torque, positive forward (reaction on the body)"/>
  <vsim:input name="brake1" unit="N*m" doc="front brake torque magnitude (opposes the spin; reaction per outboard1)"/>
  <vsim:input name="brake2" unit="N*m" doc="rear brake torque magnitude (opposes the spin; reaction per outboard2)"/>
  <vsim:input name="zr1" unit="m" doc="virtual road height under the front wheel"/>
  <vsim:input name="zr2" unit="m" doc="virtual road height under the rear wheel"/>
  <vsim:input name="u1" unit="m" doc="front strut actuator command (extension)"/>
  <vsim:input name="u2" unit="m" doc="rear strut actuator command (extension)"/>

  <vsim:strut name="strut1" point1="G" point2="D" stiffness="${k1}" damping="${c1}" preload="auto"
              actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut2" point1="H" point2="E" stiffness="${k2}" damping="${c2}" preload="auto"
              actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:gravity xyz="0 0 ${-g}"/>
  <vsim:tyre name="tyre1" type="magic_formula" model="mf1987" wheel="fwheel" centre="C1" radius="${r1}"
             kt="${kt1}" road="zr1" preload="auto" low_speed="${low_speed}"/>
  <vsim:tyre name="tyre2" type="magic_formula" model="mf1987" wheel="rwheel" centre="C2" radius="${r2}"
             kt="${kt2}" road="zr2" preload="auto" low_speed="${low_speed}"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="body" axis="0 -1 0" input="Ts"/>
  <vsim:wheel_torque name="torque1" wheel="fwheel" reaction="body" brake_reaction="lead" outboard="${outboard1}"
                     drive="drive1" brake="brake1"/>
  <vsim:wheel_torque name="torque2" wheel="rwheel" reaction="body" brake_reaction="tail" outboard="${outboard2}"
                     drive="drive2" brake="brake2"/>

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
  <vsim:output name="Fz1" type="element" element="tyre1" quantity="Fz" unit="N"/>
  <vsim:output name="Fz2" type="element" element="tyre2" quantity="Fz" unit="N"/>
  <vsim:output name="Fx1" type="element" element="tyre1" quantity="Fx" unit="N"/>
  <vsim:output name="Fx2" type="element" element="tyre2" quantity="Fx" unit="N"/>
  <vsim:output name="slip1" type="element" element="tyre1" quantity="slip" unit="-"/>
  <vsim:output name="slip2" type="element" element="tyre2" quantity="slip" unit="-"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="body.t2" unit="m/s^2"/>
  <vsim:output name="phi3_ddot" type="joint_acceleration" joint="body.r" unit="rad/s^2"/>
  <vsim:output name="x_ddot" type="joint_acceleration" joint="body.t1" unit="m/s^2"/>
  <vsim:output name="torque1" type="element" element="torque1" quantity="torque" unit="N*m"/>
  <vsim:output name="torque2" type="element" element="torque2" quantity="torque" unit="N*m"/>
</robot>
