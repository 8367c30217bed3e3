# Active twin of quarter_car_load_step.yaml: the thesis controller controllers/thesis/quarter_car_hinf.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Quarter car (thesis Ex. 5.1 parameters), passive: a 1 kN upward load step on the sprung mass.
# Closed form: tests/reference (the linear equations 5.3-5.6); static deflection
# zs = Fs (1/ks + 1/kt) = 0.09 m.
name: quarter_car_hinf_load_step
description: Quarter car, 1 kN load step on the sprung mass at t = 0.1 s - active (quarter_car_hinf) vs passive
model: ../../vehicles/models/quarter_car.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: 1000}}
output:
  dt: 0.001
  signals: [zs, zu, D, Fr, zs_ddot, Fs, u]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/thesis/quarter_car_hinf.yaml
compare: {label: passive, controller: none}
