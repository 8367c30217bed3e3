# ACTIVE twin of trailing_arm_fig9_2_rigid.yaml (thesis Fig. 9.2 dashed lines): the Ch. 9 controller
# controllers/thesis/trailing_arm.yaml (eqs. 9.1, 9.2) drives u1, u2; the compare run is the passive
# car (controller: none). The passive scenario's notes follow.
#
# Rigid-wheel variant (kt = infinity, the caption of Fig. 9.2(c)); everything else as below.
# Trailing-arm half car of Ch. 9 (App. G.1, M7.5), acceleration then outboard braking, passive
# (thesis Fig. 9.2 solid lines, panel (c) with the listing's virtual-road tyres: no slip + kt
# 500 kN/m; spec scenarios.md section 9). Geometry A = (0.15, 0.6126), B = (0.15, -1.0008)
# (the model's defaults), k 40e3, c 10e3.
#   accetor: (0,0), (1,1), (5,1), (5,0): drive1 = 800 accetor, drive2 = 400 accetor (T1, T2 =
#   -drive in listing signs), reactions on the body;
#   braking: 0 until 6 s, then 1: brake1 = 0.5 * 1146.66667 = 573.33 N m, brake2 = 0.5 *
#   1686.66667 = 843.33 N m, outboard (reactions on the arms: outboard1 = outboard2 = 1).
# The thesis's TB gate (brake on while the wheel rolls forward) is the brakes' own behaviour:
# they oppose the spin and fade to zero at rest. Variants: trailing_arm_fig9_2_rigid.yaml (kt =
# infinity, the caption of (c), FLAG F13) and trailing_arm_fig9_2_mf.yaml (panel (d)).
name: trailing_arm_fig9_2_rigid_active
description: Trailing arm (G.1), drive then outboard braking to rest, rigid wheels kt = infinity (Fig. 9.2(c) caption)
model: ../../vehicles/models/trailing_arm_rigid.urdf
parameters: {outboard1: 1, outboard2: 1}
duration: 12
initial:
  velocities: {body.t1: 1.5e-3}
inputs:
  drive1: {table: [[0, 0], [1, 800], [5, 800], [5, 0]]}
  drive2: {table: [[0, 0], [1, 400], [5, 400], [5, 0]]}
  brake1: {table: [[6, 0], [6, 573.33333]]}
  brake2: {table: [[6, 0], [6, 843.33333]]}
# Events (docs/file-formats.md#events): the brakes are released when the car comes to rest
# (v_forward falls through 0 once braking has begun), so it stays stopped and does not roll back.
when:
  - {signal: v_forward, below: 0, after: 6, stop: [brake1, brake2]}
output:
  dt: 0.01
  signals: [torque1, torque2, v_forward, x, phi3, zs, D1, D2, u1, u2, zs_ddot, phi3_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
controller: ../../controllers/thesis/trailing_arm.yaml
allow_other_model: true
label: active
compare: {label: passive, controller: none}
