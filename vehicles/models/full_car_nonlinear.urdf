<?xml version="1.0"?>
<!-- Nonlinear full car of the thesis, App. E.1 (spec models.md M6; Ch. 7.3.5, Figs. 7.6, 7.7).
     ISO 8855 axes: X forward, Y left, Z up; the listing (x down, y left, z forward) maps as
     X = z, Y = y, Z = -x (docs/conventions.md). Ground at Z = 0, the sprung-mass CG Q 1.0 m above.
     Sprung mass: translations x, y, z (world axes), then pitch ztheta about +Y (nose down
     positive, = rq(smass,1)) and roll zphi about -X (right side up positive, as the linear full
     car; = -rq(smass,2)). Corners (E.1 numbering): 1 front right (Lf, -tf), 2 front left (Lf, tf),
     3 rear right (-Lr, -tr), 4 rear left (-Lr, tr). Each unsprung mass slides along the body's
     own z axis (struts perpendicular to the body) with its joint at the wheel centre B_i, 0.7 m
     below Q in body axes; the wheel spins on it about the body's y axis.
     Struts from the wheel centre to the strut top A_i (0.5 m below Q), nominal length 0.2 m,
     with static preloads sf_i (E.1) and a Sharp actuator (command u_i, extension positive).
     Tyres: Magic Formula mf1987 (App. E.3) with vertical springs kt at the wheel centres and
     static preloads tyf_i = sf_i + (m_i + Mwheel) g, so the nominal configuration is the static
     equilibrium (tyre loads 4.73 kN front, 4.10 kN rear). Lift-off gives zero load.
     Wheel torques: drive_i and brake_i (N m) with reactions on the sprung mass (inboard, E.1);
     the brakes oppose the spin and fade to zero at rest (this replaces the thesis's TB and dz
     gates: with TB the brake lets go at standstill and the unwinding pitch rolls the car back).
     Deviations from E.1 (docs/decisions.md): wheel inertia (Iw/2, Iw, Iw/2) instead of
     (0, Iw, 0) (the loader requires physical inertias); slip relaxation replaces the FB gate;
     the tyre force is evaluated in the residual, not one step late. -->
<robot name="full_car_nonlinear" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Nonlinear full car with Magic Formula tyres, gravity and preloads (thesis App. E.1)</vsim:description>

  <vsim:parameter name="ms" value="1600" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Itheta" value="1000" unit="kg*m^2" min="0" doc="sprung-mass pitch inertia (It)"/>
  <vsim:parameter name="Iphi" value="450" unit="kg*m^2" min="0" doc="sprung-mass roll inertia (Ip)"/>
  <vsim:parameter name="Iyaw" value="1000" unit="kg*m^2" min="0" doc="sprung-mass yaw inertia"/>
  <vsim:parameter name="mu" value="25" unit="kg" min="0" doc="unsprung mass per corner, without the wheel (m1..m4)"/>
  <vsim:parameter name="Mwheel" value="25" unit="kg" min="0" doc="wheel mass"/>
  <vsim:parameter name="Iwheel" value="1" unit="kg*m^2" min="0" doc="wheel spin inertia"/>
  <vsim:parameter name="rw" value="0.3" unit="m" min="0" doc="wheel radius (unloaded)"/>
  <vsim:parameter name="k" value="20e3" unit="N/m" min="0" doc="strut stiffness (k1..k4)"/>
  <vsim:parameter name="c" value="5e3" unit="N*s/m" min="0" doc="strut damping (c1..c4)"/>
  <vsim:parameter name="kt" value="250e3" unit="N/m" min="0" doc="vertical tyre stiffness (kt1..kt4)"/>
  <vsim:parameter name="ct" value="0" unit="N*s/m" min="0" doc="vertical tyre damping (none in E.1)"/>
  <vsim:parameter name="Lf" value="1.15" unit="m" min="0" doc="CG to front axle"/>
  <vsim:parameter name="Lr" value="1.35" unit="m" min="0" doc="CG to rear axle"/>
  <vsim:parameter name="tf" value="0.75" unit="m" min="0" doc="front half-track"/>
  <vsim:parameter name="tr" value="0.75" unit="m" min="0" doc="rear half-track"/>
  <vsim:parameter name="g" value="9.81" unit="m/s^2" min="0" doc="gravitational acceleration"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.7071" min="0" doc="actuator damping ratio"/>
  <vsim:parameter name="sf_front" value="ms*g*Lr/(2*(Lf+Lr))" unit="N" doc="front strut preload sf1 = sf2 (E.1)"/>
  <vsim:parameter name="sf_rear" value="ms*g*Lf/(2*(Lf+Lr))" unit="N" doc="rear strut preload sf3 = sf4 (E.1)"/>
  <vsim:parameter name="tyf_front" value="sf_front+(mu+Mwheel)*g" unit="N" doc="front tyre preload tyf1 = tyf2 (E.1)"/>
  <vsim:parameter name="tyf_rear" value="sf_rear+(mu+Mwheel)*g" unit="N" doc="rear tyre preload tyf3 = tyf4 (E.1)"/>
  <vsim:parameter name="low_speed" value="1" unit="m/s" min="0" doc="speed below which the tyres add low-speed slip damping"/>
  <!-- The linear full car's parameter names, as aliases, so that controllers written for it
       (controllers/thesis/full_car.yaml: its U2 filters use lf, lr, kf, kr, cf, cr) run on this
       model unchanged, as the thesis ran the Ch. 7 controller on E.1 (controllers.md section 7).
       Change the model through k, c, Lf, Lr; these follow. -->
  <vsim:parameter name="lf" value="Lf" unit="m" doc="= Lf (linear full car's name)"/>
  <vsim:parameter name="lr" value="Lr" unit="m" doc="= Lr (linear full car's name)"/>
  <vsim:parameter name="kf" value="k" unit="N/m" doc="= k, front strut stiffness (linear full car's name)"/>
  <vsim:parameter name="kr" value="k" unit="N/m" doc="= k, rear strut stiffness (linear full car's name)"/>
  <vsim:parameter name="cf" value="c" unit="N*s/m" doc="= c, front strut damping (linear full car's name)"/>
  <vsim:parameter name="cr" value="c" unit="N*s/m" doc="= c, rear strut damping (linear full car's name)"/>

  <link name="world"/>
  <link name="cg_x"/>
  <link name="cg_y"/>
  <link name="cg_z"/>
  <link name="pitch"/>
  <link name="sprung">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Iphi}" ixy="0" ixz="0" iyy="${Itheta}" iyz="0" izz="${Iyaw}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         wheelbase plus 1.7 m long, track plus 0.25 m wide, its sills 0.3 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="${(Lf-Lr)/2} 0 ${0.155-rw-0.7}"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="${Lf+Lr+1.7} ${2*tf+0.25} 1.45"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <link name="unsprung1">
    <inertial><mass value="${mu}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="wheel1">
    <inertial><mass value="${Mwheel}"/>
      <inertia ixx="${Iwheel/2}" ixy="0" ixz="0" iyy="${Iwheel}" iyz="0" izz="${Iwheel/2}"/></inertial>
  </link>
  <link name="unsprung2">
    <inertial><mass value="${mu}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="wheel2">
    <inertial><mass value="${Mwheel}"/>
      <inertia ixx="${Iwheel/2}" ixy="0" ixz="0" iyy="${Iwheel}" iyz="0" izz="${Iwheel/2}"/></inertial>
  </link>
  <link name="unsprung3">
    <inertial><mass value="${mu}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="wheel3">
    <inertial><mass value="${Mwheel}"/>
      <inertia ixx="${Iwheel/2}" ixy="0" ixz="0" iyy="${Iwheel}" iyz="0" izz="${Iwheel/2}"/></inertial>
  </link>
  <link name="unsprung4">
    <inertial><mass value="${mu}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="wheel4">
    <inertial><mass value="${Mwheel}"/>
      <inertia ixx="${Iwheel/2}" ixy="0" ixz="0" iyy="${Iwheel}" iyz="0" izz="${Iwheel/2}"/></inertial>
  </link>

  <joint name="x" type="prismatic">
    <parent link="world"/><child link="cg_x"/><axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="cg_x"/><child link="cg_y"/><axis xyz="0 1 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zs" type="prismatic">
    <parent link="cg_y"/><child link="cg_z"/><origin xyz="0 0 ${rw+0.7}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="ztheta" type="continuous">
    <parent link="cg_z"/><child link="pitch"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zphi" type="continuous">
    <parent link="pitch"/><child link="sprung"/><axis xyz="-1 0 0"/>
  </joint>
  <joint name="zu1" type="prismatic">
    <parent link="sprung"/><child link="unsprung1"/>
    <origin xyz="${Lf} ${-tf} -0.7"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="spin1" type="continuous">
    <parent link="unsprung1"/><child link="wheel1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zu2" type="prismatic">
    <parent link="sprung"/><child link="unsprung2"/>
    <origin xyz="${Lf} ${tf} -0.7"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="spin2" type="continuous">
    <parent link="unsprung2"/><child link="wheel2"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zu3" type="prismatic">
    <parent link="sprung"/><child link="unsprung3"/>
    <origin xyz="${-Lr} ${-tr} -0.7"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="spin3" type="continuous">
    <parent link="unsprung3"/><child link="wheel3"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zu4" type="prismatic">
    <parent link="sprung"/><child link="unsprung4"/>
    <origin xyz="${-Lr} ${tr} -0.7"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="spin4" type="continuous">
    <parent link="unsprung4"/><child link="wheel4"/><axis xyz="0 1 0"/>
  </joint>

  <vsim:gravity xyz="0 0 ${-g}"/>
  <vsim:point name="Q" link="sprung" xyz="0 0 0"/>
  <vsim:point name="A1" link="sprung" xyz="${Lf} ${-tf} -0.5"/>
  <vsim:point name="B1" link="unsprung1" xyz="0 0 0"/>
  <vsim:point name="C1" link="wheel1" xyz="0 0 0"/>
  <vsim:point name="A2" link="sprung" xyz="${Lf} ${tf} -0.5"/>
  <vsim:point name="B2" link="unsprung2" xyz="0 0 0"/>
  <vsim:point name="C2" link="wheel2" xyz="0 0 0"/>
  <vsim:point name="A3" link="sprung" xyz="${-Lr} ${-tr} -0.5"/>
  <vsim:point name="B3" link="unsprung3" xyz="0 0 0"/>
  <vsim:point name="C3" link="wheel3" xyz="0 0 0"/>
  <vsim:point name="A4" link="sprung" xyz="${-Lr} ${tr} -0.5"/>
  <vsim:point name="B4" link="unsprung4" xyz="0 0 0"/>
  <vsim:point name="C4" link="wheel4" xyz="0 0 0"/>

  <vsim:input name="Fs" unit="N" doc="vertical load at the CG, up positive (the listing's Fs is down positive)"/>
  <vsim:input name="Ttheta" unit="N*m" doc="pitch moment, nose down positive (= M_Y ISO)"/>
  <vsim:input name="Tphi" unit="N*m" doc="roll moment, right side up positive (= -M_X ISO)"/>
  <vsim:input name="zr1" unit="m" doc="road height under tyre 1 (front right), up positive"/>
  <vsim:input name="zr2" unit="m" doc="road height under tyre 2 (front left), up positive"/>
  <vsim:input name="zr3" unit="m" doc="road height under tyre 3 (rear right), up positive"/>
  <vsim:input name="zr4" unit="m" doc="road height under tyre 4 (rear left), up positive"/>
  <vsim:input name="u1" unit="m" doc="actuator command, corner 1 (front right), extension positive"/>
  <vsim:input name="u2" unit="m" doc="actuator command, corner 2 (front left), extension positive"/>
  <vsim:input name="u3" unit="m" doc="actuator command, corner 3 (rear right), extension positive"/>
  <vsim:input name="u4" unit="m" doc="actuator command, corner 4 (rear left), extension positive"/>
  <vsim:input name="drive1" unit="N*m" doc="drive torque on wheel 1 (front right), positive forward; reaction on the sprung mass"/>
  <vsim:input name="drive2" unit="N*m" doc="drive torque on wheel 2 (front left), positive forward; reaction on the sprung mass"/>
  <vsim:input name="drive3" unit="N*m" doc="drive torque on wheel 3 (rear right), positive forward; reaction on the sprung mass"/>
  <vsim:input name="drive4" unit="N*m" doc="drive torque on wheel 4 (rear left), positive forward; reaction on the sprung mass"/>
  <vsim:input name="brake1" unit="N*m" doc="brake torque magnitude on wheel 1 (front right); opposes the spin, reaction on the sprung mass"/>
  <vsim:input name="brake2" unit="N*m" doc="brake torque magnitude on wheel 2 (front left); opposes the spin, reaction on the sprung mass"/>
  <vsim:input name="brake3" unit="N*m" doc="brake torque magnitude on wheel 3 (rear right); opposes the spin, reaction on the sprung mass"/>
  <vsim:input name="brake4" unit="N*m" doc="brake torque magnitude on wheel 4 (rear left); opposes the spin, reaction on the sprung mass"/>

  <vsim:strut name="strut1" point1="B1" point2="A1" stiffness="${k}" damping="${c}"
              preload="${sf_front}" actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:tyre name="tyre1" type="magic_formula" model="mf1987" wheel="wheel1" centre="C1"
             radius="${rw}" kt="${kt}" ct="${ct}" road="zr1" preload="${tyf_front}" low_speed="${low_speed}"/>
  <vsim:wheel_torque name="torque1" wheel="wheel1" reaction="sprung" drive="drive1" brake="brake1"/>
  <vsim:strut name="strut2" point1="B2" point2="A2" stiffness="${k}" damping="${c}"
              preload="${sf_front}" actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:tyre name="tyre2" type="magic_formula" model="mf1987" wheel="wheel2" centre="C2"
             radius="${rw}" kt="${kt}" ct="${ct}" road="zr2" preload="${tyf_front}" low_speed="${low_speed}"/>
  <vsim:wheel_torque name="torque2" wheel="wheel2" reaction="sprung" drive="drive2" brake="brake2"/>
  <vsim:strut name="strut3" point1="B3" point2="A3" stiffness="${k}" damping="${c}"
              preload="${sf_rear}" actuator="u3" wn="${wn}" delta="${delta}"/>
  <vsim:tyre name="tyre3" type="magic_formula" model="mf1987" wheel="wheel3" centre="C3"
             radius="${rw}" kt="${kt}" ct="${ct}" road="zr3" preload="${tyf_rear}" low_speed="${low_speed}"/>
  <vsim:wheel_torque name="torque3" wheel="wheel3" reaction="sprung" drive="drive3" brake="brake3"/>
  <vsim:strut name="strut4" point1="B4" point2="A4" stiffness="${k}" damping="${c}"
              preload="${sf_rear}" actuator="u4" wn="${wn}" delta="${delta}"/>
  <vsim:tyre name="tyre4" type="magic_formula" model="mf1987" wheel="wheel4" centre="C4"
             radius="${rw}" kt="${kt}" ct="${ct}" road="zr4" preload="${tyf_rear}" low_speed="${low_speed}"/>
  <vsim:wheel_torque name="torque4" wheel="wheel4" reaction="sprung" drive="drive4" brake="brake4"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="sprung" axis="0 1 0" input="Ttheta"/>
  <vsim:moment name="roll_load" link="sprung" axis="-1 0 0" input="Tphi"/>

  <vsim:output name="x" type="joint_position" joint="x" unit="m"/>
  <vsim:output name="v_forward" type="joint_velocity" joint="x" unit="m/s"/>
  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="ztheta" type="joint_position" joint="ztheta" unit="rad"/>
  <vsim:output name="zphi" type="joint_position" joint="zphi" unit="rad"/>
  <vsim:output name="zu1" type="point_position" point="C1" direction="0 0 1" unit="m"/>
  <vsim:output name="zu2" type="point_position" point="C2" direction="0 0 1" unit="m"/>
  <vsim:output name="zu3" type="point_position" point="C3" direction="0 0 1" unit="m"/>
  <vsim:output name="zu4" type="point_position" point="C4" direction="0 0 1" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="D3" type="element" element="strut3" quantity="deflection" unit="m"/>
  <vsim:output name="D4" type="element" element="strut4" quantity="deflection" unit="m"/>
  <vsim:output name="Fx1" type="element" element="tyre1" quantity="Fx" unit="N"/>
  <vsim:output name="Fx2" type="element" element="tyre2" quantity="Fx" unit="N"/>
  <vsim:output name="Fx3" type="element" element="tyre3" quantity="Fx" unit="N"/>
  <vsim:output name="Fx4" type="element" element="tyre4" quantity="Fx" unit="N"/>
  <vsim:output name="Fz1" type="element" element="tyre1" quantity="Fz" unit="N"/>
  <vsim:output name="Fz2" type="element" element="tyre2" quantity="Fz" unit="N"/>
  <vsim:output name="Fz3" type="element" element="tyre3" quantity="Fz" unit="N"/>
  <vsim:output name="Fz4" type="element" element="tyre4" quantity="Fz" unit="N"/>
  <vsim:output name="slip1" type="element" element="tyre1" quantity="slip" unit="-"/>
  <vsim:output name="slip2" type="element" element="tyre2" quantity="slip" unit="-"/>
  <vsim:output name="slip3" type="element" element="tyre3" quantity="slip" unit="-"/>
  <vsim:output name="slip4" type="element" element="tyre4" quantity="slip" unit="-"/>
  <vsim:output name="spin1" type="element" element="tyre1" quantity="spin" unit="rad/s"/>
  <vsim:output name="spin2" type="element" element="tyre2" quantity="spin" unit="rad/s"/>
  <vsim:output name="spin3" type="element" element="tyre3" quantity="spin" unit="rad/s"/>
  <vsim:output name="spin4" type="element" element="tyre4" quantity="spin" unit="rad/s"/>
  <vsim:output name="T1" type="element" element="torque1" quantity="torque" unit="N*m"/>
  <vsim:output name="T2" type="element" element="torque2" quantity="torque" unit="N*m"/>
  <vsim:output name="T3" type="element" element="torque3" quantity="torque" unit="N*m"/>
  <vsim:output name="T4" type="element" element="torque4" quantity="torque" unit="N*m"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="zs" unit="m/s^2"/>
  <vsim:output name="ztheta_ddot" type="joint_acceleration" joint="ztheta" unit="rad/s^2"/>
  <vsim:output name="zphi_ddot" type="joint_acceleration" joint="zphi" unit="rad/s^2"/>
  <vsim:output name="x_ddot" type="joint_acceleration" joint="x" unit="m/s^2"/>
  <!-- Warp and roll of the wheel centres (spec controllers.md 6.1, Lf,1 and Lf,2 with
       rho_f = (zu1 - zu2)/2, rho_r = (zu3 - zu4)/2): warp is the front axle's roll angle less
       the rear's, rho_f/tf - rho_r/tr = (zu)warp (tf + tr)/(tf tr), zero for any rigid motion
       of the four wheels; roll is (zu)roll = (rho_f + rho_r)/(tf + tr). Both right side up
       positive, as zphi. -->
  <vsim:output name="warp" type="combination" unit="rad" outputs="zu1 zu2 zu3 zu4"
               coefficients="${1/(2*tf)} ${-1/(2*tf)} ${-1/(2*tr)} ${1/(2*tr)}"/>
  <vsim:output name="roll" type="combination" unit="rad" outputs="zu1 zu2 zu3 zu4"
               coefficients="${1/(2*(tf+tr))} ${-1/(2*(tf+tr))} ${1/(2*(tf+tr))} ${-1/(2*(tf+tr))}"/>
</robot>
