# Active twin of double_wishbone_full_road_step.yaml: the thesis controller controllers/thesis/double_wishbone_full.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Full-car double wishbone (Ch. 8.2 / F.2), passive: a 1 cm road step under the right front
# tyre (1) at 0.1 s (warp, roll, pitch and heave all respond).
name: double_wishbone_full_active_road_step
description: Double-wishbone full car, 1 cm road step under the right front tyre - active (double_wishbone_full) vs passive
model: ../../vehicles/models/double_wishbone_full.urdf
duration: 2.5
inputs:
  zr1: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.002
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, zs_ddot, ztheta_ddot, zphi_ddot, u1, u2, u3, u4]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
controller: ../../controllers/thesis/double_wishbone_full.yaml
compare: {label: passive, controller: none}
