<?xml version="1.0"?>
<!-- Linear quarter car of the thesis, Ch. 2.2 (passivity) and Ch. 5.1-5.4 (Ex. 5.1):
     a sprung mass ms and an unsprung mass mu on vertical slides, a damper cs on the strut,
     a spring ks in series with a Sharp actuator (gamma(s) = wn^2/(s^2+2 delta wn s+wn^2))
     and a linear tyre spring kt to the road height zr. ISO 8855 axes: z up.
     Equations (thesis 5.3-5.6): ms zs'' = Fs - up, mu zu'' = up + Fr,
     up = cs (zs' - zu') + ks (zs - e - zu), Fr = kt (zr - zu), e = gamma u. -->
<robot name="quarter_car" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Linear quarter car with a Sharp actuator (thesis Ch. 2, Ch. 5)</vsim:description>

  <vsim:parameter name="ms" value="250" unit="kg" min="0" doc="sprung mass"/>
  <vsim:parameter name="mu" value="35" unit="kg" min="0" doc="unsprung mass"/>
  <vsim:parameter name="ks" value="12e3" unit="N/m" min="0" doc="suspension spring stiffness"/>
  <vsim:parameter name="cs" value="4e3" unit="N*s/m" min="0" doc="suspension damping"/>
  <vsim:parameter name="kt" value="150e3" unit="N/m" min="0" doc="tyre stiffness"/>
  <vsim:parameter name="wn" value="100" unit="rad/s" min="0" doc="actuator natural frequency"/>
  <vsim:parameter name="delta" value="0.7071" min="0" doc="actuator damping ratio"/>
  <vsim:parameter name="r" value="0.3" unit="m" min="0" doc="wheel radius (geometry only)"/>

  <vsim:parameter_set name="soft" doc="Ch. 2.2 soft passive suspension (road ports), = Ex. 5.1">
    <vsim:set name="ks" value="12e3"/>
    <vsim:set name="cs" value="4e3"/>
  </vsim:parameter_set>
  <vsim:parameter_set name="hard" doc="Ch. 2.2 hard passive suspension (load ports)">
    <vsim:set name="ks" value="120e3"/>
    <vsim:set name="cs" value="40e3"/>
  </vsim:parameter_set>

  <link name="world"/>
  <link name="sprung">
    <inertial><mass value="${ms}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <!-- Drawn only: a quarter of a car body, a block over the wheel. -->
    <visual><origin xyz="0 0 0.2"/><geometry><box size="1.0 0.7 0.4"/></geometry>
      <material name="body_blue"><color rgba="0.20 0.38 0.85 0.38"/></material></visual>
  </link>
  <link name="unsprung">
    <inertial><mass value="${mu}"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <joint name="zs" type="prismatic">
    <parent link="world"/><child link="sprung"/>
    <origin xyz="0 0 ${2*r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="zu" type="prismatic">
    <parent link="world"/><child link="unsprung"/>
    <origin xyz="0 0 ${r}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>

  <vsim:point name="sprung_cg" link="sprung" xyz="0 0 0"/>
  <vsim:point name="strut_top" link="sprung" xyz="0 0 0"/>
  <vsim:point name="strut_bottom" link="unsprung" xyz="0 0 0"/>
  <vsim:point name="contact" link="unsprung" xyz="0 0 ${-r}"/>

  <vsim:input name="Fs" unit="N" doc="vertical load on the sprung mass, up positive"/>
  <vsim:input name="zr" unit="m" doc="road height under the tyre, up positive"/>
  <vsim:input name="u" unit="m" doc="actuator command; positive lengthens the actuator"/>

  <vsim:strut name="strut" point1="strut_bottom" point2="strut_top"
              stiffness="${ks}" damping="${cs}" actuator="u" wn="${wn}" delta="${delta}"/>
  <vsim:spring name="tyre" point="contact" direction="0 0 1" stiffness="${kt}" road="zr"/>
  <vsim:line_force name="load" point="sprung_cg" direction="0 0 1" input="Fs"/>

  <vsim:output name="zs" type="joint_position" joint="zs" unit="m"/>
  <vsim:output name="zu" type="joint_position" joint="zu" unit="m"/>
  <vsim:output name="D" type="element" element="strut" quantity="deflection" unit="m"/>
  <vsim:output name="Fr" type="element" element="tyre" quantity="force" unit="N"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="zs" unit="m/s^2"/>
  <vsim:output name="zu_ddot" type="joint_acceleration" joint="zu" unit="m/s^2"/>
  <vsim:output name="zs_dot" type="joint_velocity" joint="zs" unit="m/s"/>
  <vsim:output name="e" type="element" element="strut" quantity="actuator_extension" unit="m"/>
</robot>
