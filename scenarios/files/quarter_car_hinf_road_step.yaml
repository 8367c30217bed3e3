# Active twin of quarter_car_road_step.yaml: the thesis controller controllers/thesis/quarter_car_hinf.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Quarter car (Ex. 5.1 parameters), passive: a 1 cm road step under the tyre.
name: quarter_car_hinf_road_step
description: Quarter car, 1 cm road step at t = 0.1 s - active (quarter_car_hinf) vs passive
model: ../../vehicles/models/quarter_car.urdf
duration: 3.0
inputs:
  zr: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.001
  signals: [zs, zu, D, Fr, zs_ddot, zr, u]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/thesis/quarter_car_hinf.yaml
compare: {label: passive, controller: none}
