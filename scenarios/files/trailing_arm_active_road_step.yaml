# Active twin of trailing_arm_road_step.yaml: the thesis controller controllers/thesis/trailing_arm.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Trailing-arm half car (Ch. 9 / G.1 geometry), standing, passive: a 1 cm virtual-road step
# under the front wheel at 0.1 s and under the rear wheel at 0.5 s.
name: trailing_arm_active_road_step
description: Trailing-arm half car, 1 cm road steps front then rear, at rest - active (trailing_arm) vs passive
model: ../../vehicles/models/trailing_arm.urdf
duration: 2.0
inputs:
  zr1: {step: {time: 0.1, value: 0.01}}
  zr2: {step: {time: 0.5, value: 0.01}}
output:
  dt: 0.002
  signals: [zs, phi3, zu1, zu2, D1, D2, x, phi1, phi2, Fr1, Fr2, zs_ddot, phi3_ddot, u1, u2]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
controller: ../../controllers/thesis/trailing_arm.yaml
compare: {label: passive, controller: none}
