<?xml version="1.0"?>
<!-- The comparison model "without trailing arm" of thesis Fig. 3.2(c), solid line (spec M7.2):
     trailing_arm_rolling.urdf (Ex. 3.1, virtual-road tyres, wheel torques) with the same
     masses, struts and tyres, but each wheel centre slides perpendicular to the sprung mass - a
     prismatic joint along the body's Z axis at C1, C2 - instead of swinging on an arm. Built by
     analogy with E.1's unsprung bodies, as the spec says (the thesis gives no listing).
     ISO 8855 axes as trailing_arm_rolling.urdf: X forward, Z up, body pitch phi3 about -Y
     (nose up positive), wheel spin about -Y (forward rolling is a negative spin).
     Bodies: sprung mass (planar joint); massless sliders 'slider1', 'slider2' on prismatic
     joints susp1, susp2 along the body Z at C1, C2 (up positive); wheels (discs m_i, I_i, r_i)
     on pins about -Y on the sliders. Struts D-C1 and E-C2, along the body Z.
     Wheel torques: every reaction, drive and brake, goes to the body (through the slider, which
     cannot turn relative to it): with no arm, inboard and outboard braking are the same.
     With no arm the horizontal wheel forces act at the wheel centres, h - r = 0.35 m below the
     CG, and are not fed into the struts: the body pitches by the load transfer alone (spec
     analysis.md 3.1, the classic (M + m) a h / L moment).
     No gravity (as all the listings). -->
<robot name="trailing_arm_no_arm" xmlns:vsim="https://github.com/vsim/vsim">
  <vsim:description>Half car without trailing arms: wheels on prismatic joints perpendicular to the body, virtual-road tyres and wheel torques (thesis Fig. 3.2(c), spec M7.2)</vsim:description>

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
  <vsim:parameter name="C1_x" value="1.3" unit="m" doc="front wheel centre, forward of Q"/>
  <vsim:parameter name="C1_z" value="-0.35" unit="m" doc="front wheel centre, above Q"/>
  <vsim:parameter name="C2_x" value="-1.3" unit="m" doc="rear wheel centre, forward of Q"/>
  <vsim:parameter name="C2_z" value="-0.35" unit="m" doc="rear wheel centre, above Q"/>
  <vsim:parameter name="D_x" value="1.3" unit="m" doc="front strut top (on the body), forward of Q"/>
  <vsim:parameter name="D_z" value="-0.1" unit="m" doc="front strut top (on the body), above Q"/>
  <vsim:parameter name="E_x" value="-1.3" unit="m" doc="rear strut top (on the body), forward of Q"/>
  <vsim:parameter name="E_z" value="-0.1" unit="m" doc="rear strut top (on the body), above Q"/>

  <link name="world"/>
  <link name="body">
    <inertial><mass value="${ms}"/>
      <inertia ixx="${Is/2}" ixy="0" ixz="0" iyy="${Is}" iyz="0" izz="${Is/2}"/></inertial>
  </link>
  <link name="slider1"/>
  <link name="slider2"/>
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
  <joint name="susp1" type="prismatic">
    <parent link="body"/><child link="slider1"/>
    <origin xyz="${C1_x} 0 ${C1_z}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="susp2" type="prismatic">
    <parent link="body"/><child link="slider2"/>
    <origin xyz="${C2_x} 0 ${C2_z}"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1e9" velocity="1e3"/>
  </joint>
  <joint name="spin1" type="continuous">
    <parent link="slider1"/><child link="fwheel"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="spin2" type="continuous">
    <parent link="slider2"/><child link="rwheel"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>

  <vsim:point name="Q" link="body" xyz="0 0 0"/>
  <vsim:point name="D" link="body" xyz="${D_x} 0 ${D_z}"/>
  <vsim:point name="E" link="body" xyz="${E_x} 0 ${E_z}"/>
  <vsim:point name="G" link="slider1" xyz="0 0 0"/>
  <vsim:point name="H" link="slider2" xyz="0 0 0"/>
  <vsim:point name="C1" link="fwheel" xyz="0 0 0"/>
  <vsim:point name="C2" link="rwheel" xyz="0 0 0"/>

  <vsim:input name="Fs" unit="N" doc="vertical load at Q, up positive (the listing's FFs is down positive)"/>
  <vsim:input name="Ts" unit="N*m" doc="pitch moment on the body, nose up positive (listing TT3)"/>
  <vsim:input name="drive1" unit="N*m" doc="front drive torque, positive forward (reaction on the body)"/>
  <vsim:input name="drive2" unit="N*m" doc="rear drive torque, positive forward (reaction on the body)"/>
  <vsim:input name="brake1" unit="N*m" doc="front brake torque magnitude (opposes the spin; reaction on the body)"/>
  <vsim:input name="brake2" unit="N*m" doc="rear brake torque magnitude (opposes the spin; reaction on the body)"/>
  <vsim:input name="zr1" unit="m" doc="virtual road height under the front wheel"/>
  <vsim:input name="zr2" unit="m" doc="virtual road height under the rear wheel"/>
  <vsim:input name="u1" unit="m" doc="front strut actuator command (extension)"/>
  <vsim:input name="u2" unit="m" doc="rear strut actuator command (extension)"/>

  <vsim:strut name="strut1" point1="G" point2="D" stiffness="${k1}" damping="${c1}"
              actuator="u1" wn="${wn}" delta="${delta}"/>
  <vsim:strut name="strut2" point1="H" point2="E" stiffness="${k2}" damping="${c2}"
              actuator="u2" wn="${wn}" delta="${delta}"/>
  <vsim:tyre name="tyre1" type="rolling" wheel="fwheel" centre="C1" radius="${r1}" kt="${kt1}" road="zr1"
             lift_off="false"/>
  <vsim:tyre name="tyre2" type="rolling" wheel="rwheel" centre="C2" radius="${r2}" kt="${kt2}" road="zr2"
             lift_off="false"/>
  <vsim:line_force name="load" point="Q" direction="0 0 1" input="Fs"/>
  <vsim:moment name="pitch_load" link="body" axis="0 -1 0" input="Ts"/>
  <vsim:wheel_torque name="torque1" wheel="fwheel" reaction="body" brake_reaction="body" outboard="0"
                     drive="drive1" brake="brake1"/>
  <vsim:wheel_torque name="torque2" wheel="rwheel" reaction="body" brake_reaction="body" outboard="0"
                     drive="drive2" brake="brake2"/>

  <vsim:output name="zs" type="joint_position" joint="body.t2" unit="m"/>
  <vsim:output name="phi3" type="joint_position" joint="body.r" unit="rad"/>
  <vsim:output name="x" type="joint_position" joint="body.t1" unit="m"/>
  <vsim:output name="v_forward" type="joint_velocity" joint="body.t1" unit="m/s"/>
  <vsim:output name="zu1" type="point_position" point="C1" direction="0 0 1" unit="m"/>
  <vsim:output name="zu2" type="point_position" point="C2" direction="0 0 1" unit="m"/>
  <vsim:output name="D1" type="element" element="strut1" quantity="deflection" unit="m"/>
  <vsim:output name="D2" type="element" element="strut2" quantity="deflection" unit="m"/>
  <vsim:output name="phi1" type="joint_sum" joints="body.r spin1" unit="rad"/>
  <vsim:output name="phi2" type="joint_sum" joints="body.r spin2" unit="rad"/>
  <vsim:output name="Fz1" type="element" element="tyre1" quantity="Fz" unit="N"/>
  <vsim:output name="Fz2" type="element" element="tyre2" quantity="Fz" unit="N"/>
  <vsim:output name="zs_ddot" type="joint_acceleration" joint="body.t2" unit="m/s^2"/>
  <vsim:output name="phi3_ddot" type="joint_acceleration" joint="body.r" unit="rad/s^2"/>
  <vsim:output name="x_ddot" type="joint_acceleration" joint="body.t1" unit="m/s^2"/>
  <vsim:output name="torque1" type="element" element="torque1" quantity="torque" unit="N*m"/>
  <vsim:output name="torque2" type="element" element="torque2" quantity="torque" unit="N*m"/>
</robot>
