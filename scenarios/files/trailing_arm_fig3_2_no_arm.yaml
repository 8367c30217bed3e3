# Fig. 3.2's third car (thesis Fig. 3.2(c), solid line; spec scenarios.md section 3, variant 1):
# the comparison model without trailing arms (spec M7.2, vehicles/models/trailing_arm_no_arm.urdf),
# each wheel on a prismatic joint perpendicular to the body, with the same masses, struts,
# tyres and inputs as trailing_arm_fig3_2.yaml (its two arm lengths): rear-wheel drive
# T2 = -2000 t N m for 0-1 s, -2000 N m for 1-2 s, 0 for 2-3 s, then inboard braking
# T1 = T2 = +1000 N m from 3 s until the car stops; the brakes are released when it stops
# (when: v_forward below 0), so it stays stopped.
# Without arms the whole load transfer goes through the struts: the steady pitch under a
# constant drive torque T on the rear wheel is phi3 = 2 N (1/k + 1/kt) / L nose up, with
# N = (ms h + (m1 + m2) r + (I1 + I2) / r) a / L and a = T / (r (M + (I1 + I2) / r^2))
# (tests/vehicles/test_no_arm.cpp checks it), i.e. 0.048 rad at 2000 N m.
name: trailing_arm_fig3_2_no_arm
description: Half car without trailing arms (M7.2), Ex. 3.1 drive then inboard braking to rest (Fig. 3.2 solid line)
model: ../../vehicles/models/trailing_arm_no_arm.urdf
label: no_arm
duration: 6
initial:
  velocities: {body.t1: 1.0e-3}
inputs:
  drive2: {table: [[0, 0], [1, 2000], [2, 2000], [2, 0]]}
  brake1: {table: [[3, 0], [3, 1000]]}
  brake2: {table: [[3, 0], [3, 1000]]}
when:
  - {signal: v_forward, below: 0, after: 3, stop: [brake1, brake2]}
output:
  dt: 0.005
  signals: [torque1, torque2, v_forward, x, phi3, zs, zu1, zu2, D1, D2, Fz1, Fz2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
