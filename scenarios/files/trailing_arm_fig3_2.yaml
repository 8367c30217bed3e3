# Trailing-arm half car, Ex. 3.1 (thesis Fig. 3.2, spec scenarios.md section 3), rolling-disc
# tyres on the compliant virtual road (no slip + kt springs, T3). Rear-wheel drive T2 = -2000 t
# N m for 0-1 s, -2000 N m for 1-2 s, 0 for 2-3 s (drive2 = -T2, reaction on the body), then
# inboard braking T1 = T2 = +1000 N m from 3 s (brake1 = brake2 = 1000, reactions on the body)
# until the car stops: the brakes oppose the spin and fade to zero at rest, which switches them
# off once the wheels stop as the thesis's table TB does, so the car stays stopped.
# A = (0.15, 0.5), B = (0.15, -0.5) (parameter set example_3_1, the figure's dashed line); the
# compare run is the dash-dotted A, B = (0.15, +-0.8). The solid line, the car without trailing
# arms (M7.2), is trailing_arm_fig3_2_no_arm.yaml.
# Speed by hand: 3000 N m s / (0.15 (1800 + 2 / 0.15^2)) = 10.6 m/s at 2 s; braking 2000 / 0.15
# / 1888.9 = 7.06 m/s^2, stopped near 4.5 s. Initial speed not stated (FLAG S-a): 1e-3 m/s.
name: trailing_arm_fig3_2
description: Trailing arm, virtual-road tyres, Ex. 3.1 drive then inboard braking to rest (Fig. 3.2)
model: ../../vehicles/models/trailing_arm_rolling.urdf
parameter_set: example_3_1
label: arms_0_5
compare: {label: arms_0_8, parameter_set: example_3_1_long}
duration: 6
initial:
  velocities: {body.t1: 1.0e-3}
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
  signals: [torque1, torque2, v_forward, x, phi3, zs, zu1, zu2, D1, D2, Fz1, Fz2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
