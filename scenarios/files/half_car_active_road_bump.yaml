# Active twin of half_car_road_bump.yaml: the thesis controller controllers/thesis/half_car.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Half car (Ex. 6.1 parameters), passive, driving over a 2 mm step at 10 m/s: the front wheel
# meets it at 0.1 s, the rear wheel (l1 + l2 = 2.5 m behind) at 0.35 s.
name: half_car_active_road_bump
description: Half car over a 2 mm road step at 10 m/s - active (half_car) vs passive
model: ../../vehicles/models/half_car.urdf
duration: 2.0
inputs:
  zr1: {step: {time: 0.1, value: 0.002}}
  zr2: {step: {time: 0.35, value: 0.002}}
output:
  dt: 0.001
  signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, u1, u2]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/thesis/half_car.yaml
compare: {label: passive, controller: none}
