# Quarter car (Ex. 5.1 parameters), passive: a 1 cm road step under the tyre.
name: quarter_car_road_step
description: Quarter car, 1 cm road step at t = 0.1 s, passive
model: ../../vehicles/models/quarter_car.urdf
duration: 3.0
inputs:
  zr: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.001
  signals: [zs, zu, D, Fr, zs_ddot, zr]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
