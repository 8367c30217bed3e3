<?xml version="1.0"?>
<!-- Linear full car of the thesis, Ch. 2.4 (passivity) and Ch. 7. Sprung mass ms with pitch
     inertia Itheta and roll inertia Iphi: heave zs, pitch ztheta (about +Y, positive = nose
     down, = theta_ISO) and roll zphi (about -X, positive = right side up, = -phi_ISO).
     Corners (thesis E.1 / Fig. 7.6 numbering): 1 front right (x = lf, y = -tf),
     2 front left (lf, +tf), 3 rear right (-lr, -tr), 4 rear left (-lr, +tr).
     Thesis eqs. 7.1-7.9: D1 = zs - lf ztheta + tf zphi - zu1, D2 = zs - lf ztheta - tf zphi - zu2,
     D3 = zs + lr ztheta + tr zphi - zu3, D4 = zs + lr ztheta - tr zphi - zu4,
     up_i = c D_i' + k (D_i - e_i), e_i = gamma u_i, Fr_i = kt (zr_i - zu_i). -->
<robot name="full_car" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Linear full car with Sharp actuators (thesis Ch. 2, Ch. 7)</vsim:description>

  <vsim:parameter name="ms" value="1600" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Itheta" value="1000" unit="kg*m^2" min="0" doc="sprung-mass pitch inertia"/>
  <vsim:parameter name="Iphi" value="450" unit="kg*m^2" min="0" doc="sprung-mass roll inertia"/>
  <vsim:parameter name="mf" value="50" unit="kg" min="0" doc="front unsprung mass (each)"/>
  <vsim:parameter name="mr" value="50" unit="kg" min="0" doc="rear unsprung mass (each)"/>
  <vsim:parameter name="kf" value="20e3" unit="N/m" min="0" doc="front suspension stiffness"/>
  <vsim:parameter name="kr" value="20e3" unit="N/m" min="0" doc="rear suspension stiffness"/>
  <vsim:parameter name="cf" value="5e3" unit="N*s/m" min="0" doc="front suspension damping"/>
  <vsim:parameter name="cr" value="5e3" unit="N*s/m" min="0" doc="rear suspension damping"/>
  <vsim:parameter name="ktf" value="250e3" unit="N/m" min="0" doc="front tyre stiffness"/>
  <vsim:parameter name="ktr" value="250e3" unit="N/m" min="0" doc="rear tyre stiffness"/>
  <vsim:parameter name="lf" value="1.15" unit="m" min="0" doc="CG to front axle"/>
  <vsim:parameter name="lr" value="1.35" unit="m" min="0" doc="CG to rear axle"/>
  <vsim:parameter name="tf" value="0.75" unit="m" min="0" doc="front half-track"/>
  <vsim:parameter name="tr" value="0.75" unit="m" min="0" doc="rear half-track"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.707" min="0" doc="actuator damping ratio (Ch. 7)"/>
  <vsim:parameter name="r" value="0.3" unit="m" min="0" doc="wheel radius (geometry only)"/>

  <vsim:parameter_set name="soft" doc="Ch. 2.4 soft passive suspension (road ports)">
    <vsim:set name="kf" value="2e3"/><vsim:set name="kr" value="2e3"/>
    <vsim:set name="cf" value="500"/><vsim:set name="cr" value="500"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="hard" doc="Ch. 2.4 hard passive suspension (load ports), = Ch. 7">
    <vsim:set name="kf" value="20e3"/><vsim:set name="kr" value="20e3"/>
    <vsim:set name="cf" value="5e3"/><vsim:set name="cr" value="5e3"/>
  </vsim:parameter_set>

  <link name="world"/>
  <link name="heave"/>
  <link name="pitch"/>
  <link name="sprung">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Iphi}" ixy="0" ixz="0" iyy="${Itheta}" iyz="0" izz="${Itheta+Iphi}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         wheelbase plus 1.7 m long, track plus 0.25 m wide, its sills 0.17 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="${(lf-lr)/2} 0 ${0.04-2*r}"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="${lf+lr+1.7} ${2*tf+0.25} 1.3"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <link name="unsprung1">
    <inertial><mass value="${mf}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="unsprung2">
    <inertial><mass value="${mf}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="unsprung3">
    <inertial><mass value="${mr}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="unsprung4">
    <inertial><mass value="${mr}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <joint name="zs" type="prismatic">
    <parent link="world"/><child link="heave"/>
    <origin xyz="0 0 ${2*r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="ztheta" type="continuous">
    <parent link="heave"/><child link="pitch"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="zphi" type="continuous">
    <parent link="pitch"/><child link="sprung"/><axis xyz="-1 0 0"/>
  </joint>
  <joint name="zu1" type="prismatic">
    <parent link="world"/><child link="unsprung1"/>
    <origin xyz="${lf} ${-tf} ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zu2" type="prismatic">
    <parent link="world"/><child link="unsprung2"/>
    <origin xyz="${lf} ${tf} ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zu3" type="prismatic">
    <parent link="world"/><child link="unsprung3"/>
    <origin xyz="${-lr} ${-tr} ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zu4" type="prismatic">
    <parent link="world"/><child link="unsprung4"/>
    <origin xyz="${-lr} ${tr} ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>

  <vsim:point name="sprung_cg" link="sprung" xyz="0 0 0"/>
  <vsim:point name="strut_top1" link="sprung" xyz="${lf} ${-tf} 0"/>
  <vsim:point name="strut_bottom1" link="unsprung1" xyz="0 0 0"/>
  <vsim:point name="contact1" link="unsprung1" xyz="0 0 ${-r}"/>
  <vsim:point name="strut_top2" link="sprung" xyz="${lf} ${tf} 0"/>
  <vsim:point name="strut_bottom2" link="unsprung2" xyz="0 0 0"/>
  <vsim:point name="contact2" link="unsprung2" xyz="0 0 ${-r}"/>
  <vsim:point name="strut_top3" link="sprung" xyz="${-lr} ${-tr} 0"/>
  <vsim:point name="strut_bottom3" link="unsprung3" xyz="0 0 0"/>
  <vsim:point name="contact3" link="unsprung3" xyz="0 0 ${-r}"/>
  <vsim:point name="strut_top4" link="sprung" xyz="${-lr} ${tr} 0"/>
  <vsim:point name="strut_bottom4" link="unsprung4" xyz="0 0 0"/>
  <vsim:point name="contact4" link="unsprung4" xyz="0 0 ${-r}"/>

  <vsim:input name="Fs" unit="N" doc="vertical load on the sprung mass, up positive"/>
  <vsim:input name="Ttheta" unit="N*m" doc="pitch moment, nose down positive (= M_Y ISO)"/>
  <vsim:input name="Tphi" unit="N*m" doc="roll moment, right side up positive (= -M_X ISO)"/>
  <vsim:input name="zr1" unit="m" doc="road height under tyre 1 (front right)"/>
  <vsim:input name="zr2" unit="m" doc="road height under tyre 2 (front left)"/>
  <vsim:input name="zr3" unit="m" doc="road height under tyre 3 (rear right)"/>
  <vsim:input name="zr4" unit="m" doc="road height under tyre 4 (rear left)"/>
  <vsim:input name="u1" unit="m" doc="actuator command, corner 1 (front right)"/>
  <vsim:input name="u2" unit="m" doc="actuator command, corner 2 (front left)"/>
  <vsim:input name="u3" unit="m" doc="actuator command, corner 3 (rear right)"/>
  <vsim:input name="u4" unit="m" doc="actuator command, corner 4 (rear left)"/>

  <vsim:strut name="strut1" point1="strut_bottom1" point2="strut_top1"
              stiffness="${kf}" damping="${cf}" actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut2" point1="strut_bottom2" point2="strut_top2"
              stiffness="${kf}" damping="${cf}" actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut3" point1="strut_bottom3" point2="strut_top3"
              stiffness="${kr}" damping="${cr}" actuator="u3" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut4" point1="strut_bottom4" point2="strut_top4"
              stiffness="${kr}" damping="${cr}" actuator="u4" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre1" point="contact1" direction="0 0 1" stiffness="${ktf}" road="zr1"/>
  <vsim:spring name="tyre2" point="contact2" direction="0 0 1" stiffness="${ktf}" road="zr2"/>
  <vsim:spring name="tyre3" point="contact3" direction="0 0 1" stiffness="${ktr}" road="zr3"/>
  <vsim:spring name="tyre4" point="contact4" direction="0 0 1" stiffness="${ktr}" road="zr4"/>
  <vsim:line_force name="load" point="sprung_cg" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="sprung" axis="0 1 0" input="Ttheta"/>
  <vsim:moment name="roll_load" link="sprung" axis="-1 0 0" input="Tphi"/>

  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="ztheta" type="joint_position" joint="ztheta" unit="rad"/>
  <vsim:output name="zphi" type="joint_position" joint="zphi" unit="rad"/>
  <vsim:output name="zu1" type="joint_position" joint="zu1" unit="m"/>
  <vsim:output name="zu2" type="joint_position" joint="zu2" unit="m"/>
  <vsim:output name="zu3" type="joint_position" joint="zu3" unit="m"/>
  <vsim:output name="zu4" type="joint_position" joint="zu4" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="D3" type="element" element="strut3" quantity="deflection" unit="m"/>
  <vsim:output name="D4" type="element" element="strut4" quantity="deflection" unit="m"/>
  <vsim:output name="Fr1" type="element" element="tyre1" quantity="force" unit="N"/>
  <vsim:output name="Fr2" type="element" element="tyre2" quantity="force" unit="N"/>
  <vsim:output name="Fr3" type="element" element="tyre3" quantity="force" unit="N"/>
  <vsim:output name="Fr4" type="element" element="tyre4" quantity="force" unit="N"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="zs" unit="m/s^2"/>
  <vsim:output name="ztheta_ddot" type="joint_acceleration" joint="ztheta" unit="rad/s^2"/>
  <vsim:output name="zphi_ddot" type="joint_acceleration" joint="zphi" unit="rad/s^2"/>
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
