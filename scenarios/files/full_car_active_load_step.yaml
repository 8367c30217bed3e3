# Active twin of full_car_load_step.yaml: the thesis controller controllers/thesis/full_car.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Full car (Ch. 7 parameters), passive: small heave, pitch and roll load steps (|angles| below
# 1e-3 rad) for comparison with the linear equations 7.1-7.9.
name: full_car_active_load_step
description: Full car, heave, pitch and roll load steps - active (full_car) vs passive
model: ../../vehicles/models/full_car.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: 500}}
  Ttheta: {step: {time: 0.6, value: 40}}
  Tphi: {step: {time: 1.2, value: 25}}
output:
  dt: 0.001
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, Fr1, Fr2, Fr3, Fr4,
            zs_ddot, ztheta_ddot, zphi_ddot, u1, u2, u3, u4]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/thesis/full_car.yaml
compare: {label: passive, controller: none}
