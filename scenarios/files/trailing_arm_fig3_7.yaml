# Trailing-arm half car, practical (compromise) geometries of Ch. 3.5 (thesis Fig. 3.7, spec
# scenarios.md section 3). Arm lengths l4 = l5 with the pivot angle from analysis.md 3.6 (root
# between wheel and CG), as parameter sets of the model: fig3_7_anti_squat_04 (design 1),
# fig3_7_anti_dive_04 (design 2, this run), fig3_7_anti_dive_06 (3, the compare run),
# fig3_7_anti_dive_08 (4); others with --params.
# Tyres not stated (FLAG S-d): rigid wheels, for which the designs are exact.
# From rest (FLAG S-a: 1e-3 m/s): drive T1 = -1500, T2 = -750 N m (drive1 = 1500, drive2 = 750,
# reactions on the body) until the forward speed reaches 12 m/s, cut by the event below when
# v_forward rises through 12 (by hand: 2250 / 0.15 = 15 kN on 1888.9 kg is 7.94 m/s^2, so about
# 1.511 s). Braking from 2 s until the car stops, outboard, with the q = 0.4 torques of Fig.
# 3.5 (FLAG S-c): brake1 = 1147, brake2 = 1687 N m. 8 s.
name: trailing_arm_fig3_7
description: Trailing arm, rigid wheels, Ch. 3.5 compromise geometries, drive to 12 m/s then outboard braking (Fig. 3.7)
model: ../../vehicles/models/trailing_arm_rigid.urdf
parameter_set: fig3_7_anti_dive_04
label: anti_dive_04
parameters: {outboard1: 1, outboard2: 1}
compare: {label: anti_dive_06, parameter_set: fig3_7_anti_dive_06}
duration: 8
initial:
  velocities: {body.t1: 1.0e-3}
inputs:
  drive1: 1500
  drive2: 750
  brake1: {table: [[2, 0], [2, 1147]]}
  brake2: {table: [[2, 0], [2, 1687]]}
# Events (docs/file-formats.md#events): the drive is cut when the car reaches 12 m/s, as the
# thesis does; the brakes are released when it comes to rest, so it does not roll back.
when:
  - {signal: v_forward, above: 12, stop: [drive1, drive2]}
  - {signal: v_forward, below: 0, after: 2, stop: [brake1, brake2]}
output:
  dt: 0.005
  signals: [torque1, torque2, v_forward, x, phi3, zs, D1, D2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
