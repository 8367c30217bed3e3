# Active twin of trailing_arm_ex3_2_torques.yaml: the thesis controller controllers/thesis/trailing_arm.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Trailing-arm half car with the Ex. 3.2 torque profile (thesis Fig. 3.5, spec scenarios.md
# section 3): from 15 m/s, accelerate with T1 = -1200 N m, T2 = -600 N m (reactions on the body)
# for 2 s, then brake with T1 = +1147 N m, T2 = +1687 N m. The thesis brakes outboard (reaction
# on the arms) on its computed anti-dive geometries with rigid tyres; here the braking is
# inboard (outboard1 = outboard2 = 0) on the default Ch. 9 geometry with virtual-road tyres,
# because the reaction body is a per-run parameter (use --set outboard1=1 --set outboard2=1
# for an all-outboard run, driving included) and the anti-dive geometries come with the
# geometry tool (issue 8). The time profile is not stated (FLAG S-b): acceleration 0-2 s,
# braking from 3 s. Speed check by hand: drive force 1800 / 0.15 = 12 kN on about 1889 kg
# (1800 kg + wheel inertias 2 * 1 / 0.15^2) gives 6.35 m/s^2, so 27.7 m/s at 2 s; the brakes
# (2834 / 0.15 = 18.9 kN) stop the car after 2.77 s, near t = 5.77 s. The run ends at 5.6 s,
# before it would roll backwards (time tables only; brake switch-off needs a later issue).
name: trailing_arm_active_ex3_2_torques
description: Trailing-arm half car, Ex. 3.2 torque profile from 15 m/s, inboard braking (to 5.6 s) - active (trailing_arm) vs passive
model: ../../vehicles/models/trailing_arm.urdf
duration: 5.6
initial:
  velocities: {body.t1: 15.0}
inputs:
  T1:
    table: [[0, -1200], [2, -1200], [2, 0], [3, 0], [3, 1147]]
  T2:
    table: [[0, -600], [2, -600], [2, 0], [3, 0], [3, 1687]]
output:
  dt: 0.005
  signals: [T1, T2, v_forward, x, phi3, zs, D1, D2, x_ddot, phi3_ddot, u1, u2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
controller: ../../controllers/thesis/trailing_arm.yaml
compare: {label: passive, controller: none}
