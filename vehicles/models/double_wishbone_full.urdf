<?xml version="1.0"?>
<!-- Full-car double-wishbone model of the thesis Ch. 8.2 / App. F.2 (spec M9).
     ISO 8855 axes (X forward, Y left, Z up); the listing (x down, y left, z forward) maps as
     X = z, Y = y, Z = -x (docs/conventions.md). Corners as the thesis: 1 right front (Y < 0,
     X = +lf), 2 left front, 3 right rear (X = -lr), 4 left rear; every corner has M8's lateral
     geometry. Sprung mass: heave Z, then pitch ztheta about +Y (ISO pitch, nose down), then roll
     zphi about the body +X (ISO roll). Per corner a massless upper and lower wishbone pinned
     about the body X axis and an upright pinned on the upper wishbone; the loop closes at D_i
     along the upright's own Y and Z axes, with the upright and lower-wishbone angles dependent
     as in F.2. Sharp struts R_i-S_i, vertical tyre springs at T_i. No gravity. -->
<robot name="double_wishbone_full" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Full-car double-wishbone model (thesis Ch. 8.2, App. F.2)</vsim:description>
  <vsim:parameter name="ms" value="625" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Itheta" value="260" unit="kg*m^2" min="0" doc="pitch inertia"/>
  <vsim:parameter name="Iphi" value="170" unit="kg*m^2" min="0" doc="roll inertia"/>
  <vsim:parameter name="Iyaw" value="2000" unit="kg*m^2" min="0" doc="yaw inertia of the listing (unused: no yaw motion; 2000 with 170 and 260 breaks the triangle inequality, so the body uses Itheta+Iphi)"/>
  <vsim:parameter name="m1" value="46" unit="kg" min="0" doc="corner 1 unsprung mass"/>
  <vsim:parameter name="I1" value="0.1" unit="kg*m^2" min="0" doc="corner 1 upright inertia"/>
  <vsim:parameter name="k1" value="2000" unit="N/m" min="0" doc="corner 1 strut stiffness"/>
  <vsim:parameter name="c1" value="500" unit="N*s/m" min="0" doc="corner 1 strut damping"/>
  <vsim:parameter name="kt1" value="250e3" unit="N/m" min="0" doc="corner 1 tyre stiffness"/>
  <vsim:parameter name="m2" value="46" unit="kg" min="0" doc="corner 2 unsprung mass"/>
  <vsim:parameter name="I2" value="0.1" unit="kg*m^2" min="0" doc="corner 2 upright inertia"/>
  <vsim:parameter name="k2" value="2000" unit="N/m" min="0" doc="corner 2 strut stiffness"/>
  <vsim:parameter name="c2" value="500" unit="N*s/m" min="0" doc="corner 2 strut damping"/>
  <vsim:parameter name="kt2" value="250e3" unit="N/m" min="0" doc="corner 2 tyre stiffness"/>
  <vsim:parameter name="m3" value="60" unit="kg" min="0" doc="corner 3 unsprung mass"/>
  <vsim:parameter name="I3" value="0.1" unit="kg*m^2" min="0" doc="corner 3 upright inertia"/>
  <vsim:parameter name="k3" value="2000" unit="N/m" min="0" doc="corner 3 strut stiffness"/>
  <vsim:parameter name="c3" value="500" unit="N*s/m" min="0" doc="corner 3 strut damping"/>
  <vsim:parameter name="kt3" value="250e3" unit="N/m" min="0" doc="corner 3 tyre stiffness"/>
  <vsim:parameter name="m4" value="60" unit="kg" min="0" doc="corner 4 unsprung mass"/>
  <vsim:parameter name="I4" value="0.1" unit="kg*m^2" min="0" doc="corner 4 upright inertia"/>
  <vsim:parameter name="k4" value="2000" unit="N/m" min="0" doc="corner 4 strut stiffness"/>
  <vsim:parameter name="c4" value="500" unit="N*s/m" min="0" doc="corner 4 strut damping"/>
  <vsim:parameter name="kt4" value="250e3" unit="N/m" min="0" doc="corner 4 tyre stiffness"/>
  <vsim:parameter name="lf" value="1.5" unit="m" min="0" doc="CG to front axle"/>
  <vsim:parameter name="lr" value="1.5" unit="m" min="0" doc="CG to rear axle"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.707" min="0" doc="actuator damping ratio"/>

  <vsim:parameter name="r" value="0.15" unit="m" min="0" doc="wheel radius, drawn only: the wheel centre P_i is 0.15 m above the tyre spring point T_i"/>

  <link name="world"/>
  <link name="heave"/>
  <link name="pitch"/>
  <link name="body">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Iphi}" ixy="0" ixz="0" iyy="${Itheta}" iyz="0" izz="${Itheta+Iphi}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         wheelbase plus 1.6 m long, 2.3 m wide (the wishbones' inner pivots inside), its sills 0.15 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="${(lf-lr)/2} 0 -0.36"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="${lf+lr+1.6} 2.3 1.1"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <joint name="zs" type="prismatic">
    <parent link="world"/><child link="heave"/>
    <origin xyz="0 0 0.35"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="ztheta" type="continuous">
    <parent link="heave"/><child link="pitch"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zphi" type="continuous">
    <parent link="pitch"/><child link="body"/><axis xyz="1 0 0"/>
  </joint>
  <link name="upper1"/>
  <link name="lower1"/>
  <link name="upright1">
    <inertial><origin xyz="0 -0.1 -0.05"/><mass value="${m1}"/>
      <inertia ixx="${I1}" ixy="0" ixz="0" iyy="${I1}" iyz="0" izz="${I1}"/></inertial>
  </link>
  <joint name="upper1" type="continuous">
    <parent link="body"/><child link="upper1"/>
    <origin xyz="${lf} -0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower1" type="continuous">
    <parent link="body"/><child link="lower1"/>
    <origin xyz="${lf} -1 -0.25"/><axis xyz="1 0 0"/>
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
    <origin xyz="${lf} 0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower2" type="continuous">
    <parent link="body"/><child link="lower2"/>
    <origin xyz="${lf} 1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright2" type="continuous">
    <parent link="upper2"/><child link="upright2"/>
    <origin xyz="0 0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>
  <link name="upper3"/>
  <link name="lower3"/>
  <link name="upright3">
    <inertial><origin xyz="0 -0.1 -0.05"/><mass value="${m3}"/>
      <inertia ixx="${I3}" ixy="0" ixz="0" iyy="${I3}" iyz="0" izz="${I3}"/></inertial>
  </link>
  <joint name="upper3" type="continuous">
    <parent link="body"/><child link="upper3"/>
    <origin xyz="${-lr} -0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower3" type="continuous">
    <parent link="body"/><child link="lower3"/>
    <origin xyz="${-lr} -1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright3" type="continuous">
    <parent link="upper3"/><child link="upright3"/>
    <origin xyz="0 -0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>
  <link name="upper4"/>
  <link name="lower4"/>
  <link name="upright4">
    <inertial><origin xyz="0 0.1 -0.05"/><mass value="${m4}"/>
      <inertia ixx="${I4}" ixy="0" ixz="0" iyy="${I4}" iyz="0" izz="${I4}"/></inertial>
  </link>
  <joint name="upper4" type="continuous">
    <parent link="body"/><child link="upper4"/>
    <origin xyz="${-lr} 0.94 0.05"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="lower4" type="continuous">
    <parent link="body"/><child link="lower4"/>
    <origin xyz="${-lr} 1 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="upright4" type="continuous">
    <parent link="upper4"/><child link="upright4"/>
    <origin xyz="0 0.46 -0.2"/><axis xyz="1 0 0"/>
  </joint>

  <vsim:point name="Q" link="body" xyz="0 0 0"/>
  <vsim:input name="Fs" unit="N" doc="vertical load at Q, up positive (listing FFs is down positive)"/>
  <vsim:input name="Ttheta" unit="N*m" doc="pitch moment about +Y (listing FFpitch)"/>
  <vsim:input name="Tphi" unit="N*m" doc="roll moment about +X (listing FFroll)"/>
  <vsim:input name="zr1" unit="m" doc="road height under tyre 1"/>
  <vsim:input name="zr2" unit="m" doc="road height under tyre 2"/>
  <vsim:input name="zr3" unit="m" doc="road height under tyre 3"/>
  <vsim:input name="zr4" unit="m" doc="road height under tyre 4"/>
  <vsim:input name="u1" unit="m" doc="actuator 1 command (extension)"/>
  <vsim:input name="u2" unit="m" doc="actuator 2 command (extension)"/>
  <vsim:input name="u3" unit="m" doc="actuator 3 command (extension)"/>
  <vsim:input name="u4" unit="m" doc="actuator 4 command (extension)"/>
  <vsim:point name="R1" link="body" xyz="${lf} -1.04 0.25"/>
  <vsim:point name="S1" link="upright1" xyz="0 0 -0.05"/>
  <vsim:point name="P1" link="upright1" xyz="0 -0.1 -0.05"/>
  <vsim:point name="T1" link="upright1" xyz="0 -0.1 -0.2"/>
  <vsim:point name="D1_upright" link="upright1" xyz="0 0 -0.1"/>
  <vsim:point name="D1_lower" link="lower1" xyz="0 -0.4 0"/>
  <vsim:point name="R2" link="body" xyz="${lf} 1.04 0.25"/>
  <vsim:point name="S2" link="upright2" xyz="0 0 -0.05"/>
  <vsim:point name="P2" link="upright2" xyz="0 0.1 -0.05"/>
  <vsim:point name="T2" link="upright2" xyz="0 0.1 -0.2"/>
  <vsim:point name="D2_upright" link="upright2" xyz="0 0 -0.1"/>
  <vsim:point name="D2_lower" link="lower2" xyz="0 0.4 0"/>
  <vsim:point name="R3" link="body" xyz="${-lr} -1.04 0.25"/>
  <vsim:point name="S3" link="upright3" xyz="0 0 -0.05"/>
  <vsim:point name="P3" link="upright3" xyz="0 -0.1 -0.05"/>
  <vsim:point name="T3" link="upright3" xyz="0 -0.1 -0.2"/>
  <vsim:point name="D3_upright" link="upright3" xyz="0 0 -0.1"/>
  <vsim:point name="D3_lower" link="lower3" xyz="0 -0.4 0"/>
  <vsim:point name="R4" link="body" xyz="${-lr} 1.04 0.25"/>
  <vsim:point name="S4" link="upright4" xyz="0 0 -0.05"/>
  <vsim:point name="P4" link="upright4" xyz="0 0.1 -0.05"/>
  <vsim:point name="T4" link="upright4" xyz="0 0.1 -0.2"/>
  <vsim:point name="D4_upright" link="upright4" xyz="0 0 -0.1"/>
  <vsim:point name="D4_lower" link="lower4" xyz="0 0.4 0"/>

  <vsim:loop name="loop1_y" point1="D1_lower" point2="D1_upright" direction="0 1 0" frame="link upright1" dependent="upright1 lower1"/>
  <vsim:loop name="loop1_z" point1="D1_lower" point2="D1_upright" direction="0 0 1" frame="link upright1" dependent="upright1 lower1"/>
  <vsim:strut name="strut1" point1="S1" point2="R1" stiffness="${k1}" damping="${c1}"
              actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre1" point="T1" direction="0 0 1" stiffness="${kt1}" road="zr1"/>
  <vsim:loop name="loop2_y" point1="D2_lower" point2="D2_upright" direction="0 1 0" frame="link upright2" dependent="upright2 lower2"/>
  <vsim:loop name="loop2_z" point1="D2_lower" point2="D2_upright" direction="0 0 1" frame="link upright2" dependent="upright2 lower2"/>
  <vsim:strut name="strut2" point1="S2" point2="R2" stiffness="${k2}" damping="${c2}"
              actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre2" point="T2" direction="0 0 1" stiffness="${kt2}" road="zr2"/>
  <vsim:loop name="loop3_y" point1="D3_lower" point2="D3_upright" direction="0 1 0" frame="link upright3" dependent="upright3 lower3"/>
  <vsim:loop name="loop3_z" point1="D3_lower" point2="D3_upright" direction="0 0 1" frame="link upright3" dependent="upright3 lower3"/>
  <vsim:strut name="strut3" point1="S3" point2="R3" stiffness="${k3}" damping="${c3}"
              actuator="u3" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre3" point="T3" direction="0 0 1" stiffness="${kt3}" road="zr3"/>
  <vsim:loop name="loop4_y" point1="D4_lower" point2="D4_upright" direction="0 1 0" frame="link upright4" dependent="upright4 lower4"/>
  <vsim:loop name="loop4_z" point1="D4_lower" point2="D4_upright" direction="0 0 1" frame="link upright4" dependent="upright4 lower4"/>
  <vsim:strut name="strut4" point1="S4" point2="R4" stiffness="${k4}" damping="${c4}"
              actuator="u4" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre4" point="T4" direction="0 0 1" stiffness="${kt4}" road="zr4"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="body" axis="0 1 0" input="Ttheta"/>
  <vsim:moment name="roll_load" link="body" axis="1 0 0" input="Tphi"/>

  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="ztheta" type="joint_position" joint="ztheta" unit="rad"/>
  <vsim:output name="zphi" type="joint_position" joint="zphi" unit="rad"/>
  <vsim:output name="zu1" type="point_position" point="P1" direction="0 0 1" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="Fr1" type="element" element="tyre1" quantity="force" unit="N"/>
  <vsim:output name="zu1_ddot" type="point_acceleration" point="P1" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zu2" type="point_position" point="P2" direction="0 0 1" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="Fr2" type="element" element="tyre2" quantity="force" unit="N"/>
  <vsim:output name="zu2_ddot" type="point_acceleration" point="P2" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zu3" type="point_position" point="P3" direction="0 0 1" unit="m"/>
  <vsim:output name="D3" type="element" element="strut3" quantity="deflection" unit="m"/>
  <vsim:output name="Fr3" type="element" element="tyre3" quantity="force" unit="N"/>
  <vsim:output name="zu3_ddot" type="point_acceleration" point="P3" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zu4" type="point_position" point="P4" direction="0 0 1" unit="m"/>
  <vsim:output name="D4" type="element" element="strut4" quantity="deflection" unit="m"/>
  <vsim:output name="Fr4" type="element" element="tyre4" quantity="force" unit="N"/>
  <vsim:output name="zu4_ddot" type="point_acceleration" point="P4" direction="0 0 1" unit="m/s^2"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="zs" unit="m/s^2"/>
  <vsim:output name="ztheta_ddot" type="joint_acceleration" joint="ztheta" unit="rad/s^2"/>
  <vsim:output name="zphi_ddot" type="joint_acceleration" joint="zphi" unit="rad/s^2"/>
  <!-- Warp and roll of the wheel centres P_i, 1.5 m either side of the centre line
       (0.94 + 0.46 + 0.1: tf = tr = 1.5 m), by spec controllers.md 6.1 (Lf,1, Lf,2) with
       rho_f = (zu1 - zu2)/2, rho_r = (zu3 - zu4)/2 on the corners 1 FR, 2 FL, 3 RR, 4 RL:
       warp is the front axle's roll angle less the rear's, rho_f/tf - rho_r/tr
       = (zu)warp (tf + tr)/(tf tr), zero for any rigid motion of the four wheels, positive for
       zr1 = zr4 > 0 > zr2 = zr3 as in the linear full car; roll is the wheels' roll angle
       -(rho_f + rho_r)/(tf + tr), left side up positive as this model's zphi (ISO). -->
  <vsim:output name="warp" type="combination" unit="rad" outputs="zu1 zu2 zu3 zu4"
               coefficients="${1/3} ${-1/3} ${-1/3} ${1/3}"/>
  <vsim:output name="roll" type="combination" unit="rad" outputs="zu1 zu2 zu3 zu4"
               coefficients="${-1/6} ${1/6} ${-1/6} ${1/6}"/>
</robot>
