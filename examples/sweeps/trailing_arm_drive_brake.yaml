# The case of trailing_arm_pivot_squat_dive.yaml: the trailing-arm half car with rigid wheels
# (the Ch. 9 geometry by default), driven from rest (1500 and 750 N m, reactions on the body)
# until 1.511 s, then from 2 s braked outboard with the q = 0.4 torques of thesis Fig. 3.5/3.7
# (1147 and 1687 N m), to 3 s, while it still brakes (as scenarios/files/trailing_arm_fig3_7.yaml,
# which brakes to rest).
name: trailing_arm_drive_brake
description: Trailing arm, rigid wheels, drive then outboard braking
model: ../../vehicles/models/trailing_arm_rigid.urdf
parameters: {outboard1: 1, outboard2: 1}
duration: 3
initial:
  velocities: {body.t1: 1.0e-3}
inputs:
  drive1: {table: [[0, 1500], [1.511, 1500], [1.511, 0]]}
  drive2: {table: [[0, 750], [1.511, 750], [1.511, 0]]}
  brake1: {table: [[2, 0], [2, 1147]]}
  brake2: {table: [[2, 0], [2, 1687]]}
output:
  dt: 0.01
  signals: [phi3, zs, v_forward]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
