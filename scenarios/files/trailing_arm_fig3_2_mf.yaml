# Fig. 3.2 (Ex. 3.1) on the second tyre representation: Magic Formula tyres (mf1987) with
# vertical springs kt = 500 kN/m, gravity and static preloads (trailing_arm_mf.urdf, FLAG T-b).
# Inputs, geometry and duration as trailing_arm_fig3_2.yaml. With slip the drive and brake
# forces are those the tyres can transmit at their loads; the car still ends at rest.
name: trailing_arm_fig3_2_mf
description: Trailing arm, Magic Formula tyres, Ex. 3.1 drive then inboard braking to rest (Fig. 3.2)
model: ../../vehicles/models/trailing_arm_mf.urdf
parameter_set: example_3_1
label: arms_0_5
compare: {label: arms_0_8, parameter_set: example_3_1_long}
duration: 6
initial:
  velocities: {body.t1: 1.0e-3, spin1: -6.6667e-3, spin2: -6.6667e-3}
inputs:
  drive2: {table: [[0, 0], [1, 2000], [2, 2000], [2, 0]]}
  brake1: {table: [[3, 0], [3, 1000]]}
  brake2: {table: [[3, 0], [3, 1000]]}
# Events (docs/file-formats.md#events): the brakes are released when the car comes to rest
# (v_forward falls through 0 once braking has begun), so it stays stopped and does not roll back.
when:
  - {signal: v_forward, below: 0, after: 3, stop: [brake1, brake2]}
output:
  dt: 0.005
  signals: [torque1, torque2, v_forward, x, phi3, zs, zu1, zu2, D1, D2, Fx1, Fx2, Fz1, Fz2, slip1, slip2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
