# Trailing-arm half car with rigid wheels (kt = infinity, no slip; M7.3), perfect anti-squat /
# anti-dive designs of Ex. 3.2 (thesis Fig. 3.5; spec scenarios.md section 3). The geometry of
# each design is a parameter set of the model, computed from (3.6), (3.8), (3.10), (3.11):
#   fig3_5_anti_dive (design 2, this run), fig3_5_anti_squat (design 1, the compare run),
#   fig3_5_combined (design 3: vsim run ... --params fig3_5_combined).
# From 15 m/s: drive T1 = -1200, T2 = -600 N m (listing signs; drive1 = 1200, drive2 = 600,
# reactions on the body) for 0-2 s; brakes 1147 and 1687 N m from 3 s (outboard: reactions on
# the arms) until the car stops; the brakes fade to zero at rest, so it stays stopped.
# Time profile not stated (FLAG S-b). Expected (Ch. 3.2): the anti-squat design keeps phi3 = 0
# while driving (T1/T2 = 2 gives p exactly), the anti-dive design while braking (q = 0.4).
name: trailing_arm_fig3_5
description: Trailing arm, rigid wheels, Ex. 3.2 anti-squat vs anti-dive designs (Fig. 3.5)
model: ../../vehicles/models/trailing_arm_rigid.urdf
parameter_set: fig3_5_anti_dive
label: anti_dive
parameters: {outboard1: 1, outboard2: 1}
compare: {label: anti_squat, parameter_set: fig3_5_anti_squat}
duration: 8
initial:
  velocities: {body.t1: 15.0}
inputs:
  drive1: {table: [[0, 1200], [2, 1200], [2, 0]]}
  drive2: {table: [[0, 600], [2, 600], [2, 0]]}
  brake1: {table: [[3, 0], [3, 1147]]}
  brake2: {table: [[3, 0], [3, 1687]]}
# Events (docs/file-formats.md#events): the brakes are released when the car comes to rest
# (v_forward falls through 0 once braking has begun), so it stays stopped and does not roll back.
when:
  - {signal: v_forward, below: 0, after: 3, stop: [brake1, brake2]}
output:
  dt: 0.005
  signals: [torque1, torque2, v_forward, x, phi3, zs, D1, D2, phi1, phi2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
