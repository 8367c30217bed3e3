# Full-car double wishbone (Ch. 8.2 / F.2), passive: a 1 cm road step under the right front
# tyre (1) at 0.1 s (warp, roll, pitch and heave all respond).
name: double_wishbone_full_road_step
description: Double-wishbone full car, 1 cm road step under the right front tyre
model: ../../vehicles/models/double_wishbone_full.urdf
duration: 2.5
inputs:
  zr1: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.002
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, zs_ddot, ztheta_ddot, zphi_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
