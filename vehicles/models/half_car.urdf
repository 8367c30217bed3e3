<?xml version="1.0"?>
<!-- Linear half car (pitch plane) of the thesis, Ch. 2.3 (passivity) and Ch. 6 (Ex. 6.1).
     Sprung mass ms with pitch inertia Ipsi: heave zs and pitch zpsi (positive = nose up, so
     zpsi = -theta_ISO; the joint axis is -Y). Corner 1 is the front, at x = +l1; corner 2 the
     rear, at x = -l2. Unsprung masses on vertical slides, struts with a damper on the total
     deflection D_i and a spring in series with a Sharp actuator, linear tyre springs to the
     road heights zr1, zr2. Thesis eqs. 6.1-6.6:
       ms zs'' = Fs - up1 - up2,  Ipsi zpsi'' = Fpsi - l1 up1 + l2 up2,
       D1 = zs + l1 zpsi - zu1,   D2 = zs - l2 zpsi - zu2. -->
<robot name="half_car" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Linear half car, pitch plane, with Sharp actuators (thesis Ch. 2, Ch. 6)</vsim:description>

  <vsim:parameter name="ms" value="1600" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="Ipsi" value="1000" unit="kg*m^2" min="0" doc="sprung-mass pitch inertia"/>
  <vsim:parameter name="m1" value="100" unit="kg" min="0" doc="front unsprung mass"/>
  <vsim:parameter name="m2" value="100" unit="kg" min="0" doc="rear unsprung mass"/>
  <vsim:parameter name="k1" value="40e3" unit="N/m" min="0" doc="front suspension stiffness"/>
  <vsim:parameter name="k2" value="40e3" unit="N/m" min="0" doc="rear suspension stiffness"/>
  <vsim:parameter name="c1" value="10e3" unit="N*s/m" min="0" doc="front suspension damping"/>
  <vsim:parameter name="c2" value="10e3" unit="N*s/m" min="0" doc="rear suspension damping"/>
  <vsim:parameter name="kt1" value="500e3" unit="N/m" min="0" doc="front tyre stiffness"/>
  <vsim:parameter name="kt2" value="500e3" unit="N/m" min="0" doc="rear tyre stiffness"/>
  <vsim:parameter name="l1" value="1.15" unit="m" min="0" doc="CG to front axle"/>
  <vsim:parameter name="l2" value="1.35" unit="m" min="0" doc="CG to rear axle"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.7071" min="0" doc="actuator damping ratio"/>
  <vsim:parameter name="r" value="0.3" unit="m" min="0" doc="wheel radius (geometry only)"/>

  <vsim:parameter_set name="soft" doc="Ch. 2.3 soft passive suspension (road ports)">
    <vsim:set name="k1" value="4e3"/><vsim:set name="k2" value="4e3"/>
    <vsim:set name="c1" value="1e3"/><vsim:set name="c2" value="1e3"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="hard" doc="Ch. 2.3 hard passive suspension (load ports), = Ex. 6.1">
    <vsim:set name="k1" value="40e3"/><vsim:set name="k2" value="40e3"/>
    <vsim:set name="c1" value="10e3"/><vsim:set name="c2" value="10e3"/>
  </vsim:parameter_set>

  <link name="world"/>
  <link name="heave"/>
  <link name="sprung">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Ipsi/2}" ixy="0" ixz="0" iyy="${Ipsi}" iyz="0" izz="${Ipsi/2}"/></inertial>
    <!-- Drawn only (docs/file-formats.md, "Visuals"): the car-body shell of scripts/make_car_body.py,
         wheelbase plus 1.7 m long, 1.75 m wide, its sills 0.17 m above the ground; translucent,
         so the suspension inside stays visible. -->
    <visual><origin xyz="${(l1-l2)/2} 0 ${0.04-2*r}"/>
      <geometry><mesh filename="meshes/car_body.obj" scale="${l1+l2+1.7} 1.75 1.3"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <link name="unsprung1">
    <inertial><mass value="${m1}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="unsprung2">
    <inertial><mass value="${m2}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <joint name="zs" type="prismatic">
    <parent link="world"/><child link="heave"/>
    <origin xyz="0 0 ${2*r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zpsi" type="continuous">
    <parent link="heave"/><child link="sprung"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="zu1" type="prismatic">
    <parent link="world"/><child link="unsprung1"/>
    <origin xyz="${l1} 0 ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zu2" type="prismatic">
    <parent link="world"/><child link="unsprung2"/>
    <origin xyz="${-l2} 0 ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>

  <vsim:point name="sprung_cg" link="sprung" xyz="0 0 0"/>
  <vsim:point name="strut_top1" link="sprung" xyz="${l1} 0 0"/>
  <vsim:point name="strut_top2" link="sprung" xyz="${-l2} 0 0"/>
  <vsim:point name="strut_bottom1" link="unsprung1" xyz="0 0 0"/>
  <vsim:point name="strut_bottom2" link="unsprung2" xyz="0 0 0"/>
  <vsim:point name="contact1" link="unsprung1" xyz="0 0 ${-r}"/>
  <vsim:point name="contact2" link="unsprung2" xyz="0 0 ${-r}"/>

  <vsim:input name="Fs" unit="N" doc="vertical load on the sprung mass, up positive"/>
  <vsim:input name="Fpsi" unit="N*m" doc="pitch moment on the sprung mass, nose up positive (= -M_Y ISO)"/>
  <vsim:input name="zr1" unit="m" doc="road height under the front tyre"/>
  <vsim:input name="zr2" unit="m" doc="road height under the rear tyre"/>
  <vsim:input name="u1" unit="m" doc="front actuator command"/>
  <vsim:input name="u2" unit="m" doc="rear actuator command"/>

  <vsim:strut name="strut1" point1="strut_bottom1" point2="strut_top1"
              stiffness="${k1}" damping="${c1}" actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut2" point1="strut_bottom2" point2="strut_top2"
              stiffness="${k2}" damping="${c2}" actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre1" point="contact1" direction="0 0 1" stiffness="${kt1}" road="zr1"/>
  <vsim:spring name="tyre2" point="contact2" direction="0 0 1" stiffness="${kt2}" road="zr2"/>
  <vsim:line_force name="load" point="sprung_cg" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="sprung" axis="0 -1 0" input="Fpsi"/>

  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="zpsi" type="joint_position" joint="zpsi" unit="rad"/>
  <vsim:output name="zu1" type="joint_position" joint="zu1" unit="m"/>
  <vsim:output name="zu2" type="joint_position" joint="zu2" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="Fr1" type="element" element="tyre1" quantity="force" unit="N"/>
  <vsim:output name="Fr2" type="element" element="tyre2" quantity="force" unit="N"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="zs" unit="m/s^2"/>
  <vsim:output name="zpsi_ddot" type="joint_acceleration" joint="zpsi" unit="rad/s^2"/>
  <vsim:output name="zu1_ddot" type="joint_acceleration" joint="zu1" unit="m/s^2"/>
  <vsim:output name="zu2_ddot" type="joint_acceleration" joint="zu2" unit="m/s^2"/>
</robot>
