# Trailing-arm half car, Ex. 3.1 (thesis Fig. 3.2, spec scenarios.md section 3): rear-wheel
# drive T2 = -2000 t N m for 0-1 s, -2000 N m for 1-2 s, 0 for 2-3 s, then inboard braking
# T1 = T2 = +1000 N m (reactions on the body: outboard1 = outboard2 = 0, the defaults).
# Virtual-road tyres (rolling without slip + kt springs), A = (0.15, 0.5), B = (0.15, -0.5).
# Use --params example_3_1_long for the A, B = (0.15, +-0.8) variant.
# The thesis switches each brake off once its wheel stops; that needs a state-dependent input
# (a later issue). Here time tables only: the drive impulse of 3000 N m s gives about
# 3000 / (0.15 * (1800 + 2 * 1 / 0.15^2)) = 10.6 m/s, the brakes decelerate at about
# 2000 / (0.15 * 1888.9) = 7.1 m/s^2, so the car would stop near t = 4.5 s: the run ends at
# 4.4 s, before it would roll backwards (the figure's 6 s include the stopped part).
name: trailing_arm_ex3_1
description: Trailing-arm half car, Ex. 3.1 acceleration then inboard braking (to 4.4 s)
model: ../../vehicles/models/trailing_arm.urdf
parameter_set: example_3_1
duration: 4.4
initial:
  velocities: {body.t1: 1.0e-3}
inputs:
  T2:
    table: [[0, 0], [1, -2000], [2, -2000], [2, 0], [3, 0], [3, 1000]]
  T1:
    table: [[3, 0], [3, 1000]]
output:
  dt: 0.005
  signals: [T1, T2, v_forward, x, phi3, zs, zu1, zu2, D1, D2, phi1, phi2, x_ddot, zs_ddot, phi3_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
