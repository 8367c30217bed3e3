# Active twin of half_car_load_step.yaml: the thesis controller controllers/thesis/half_car.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Half car (Ex. 6.1 parameters), passive: a 500 N heave load at 0.1 s and a 40 N m nose-up
# pitch moment at 1.0 s. Small loads keep |zpsi| < 1e-3 rad, so the response is that of the
# linear equations 6.1-6.6 to within the bound stated in docs/verification.md.
name: half_car_active_load_step
description: Half car, heave load step then pitch moment step - active (half_car) vs passive
model: ../../vehicles/models/half_car.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: 500}}
  Fpsi: {step: {time: 1.0, value: 40}}
output:
  dt: 0.001
  signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, u1, u2]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/thesis/half_car.yaml
compare: {label: passive, controller: none}
