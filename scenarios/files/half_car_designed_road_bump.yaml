# The half car with the controller designed in docs/design-walkthrough.md: K = K1 U2 written by
# vsim design structure / loopshape / compose (controllers/designed/half_car_K.yaml, a copy of
# the walkthrough's half_car_K.yaml); the compare run is the passive twin (controller: none),
# i.e. half_car_road_bump.yaml. Inputs: a 2 mm road step at 10 m/s (front wheel at 0.1 s, rear at 0.35 s).
name: half_car_designed_road_bump
description: Half car over a 2 mm road step at 10 m/s - designed K = K1 U2 vs passive
model: ../../vehicles/models/half_car.urdf
duration: 2.0
inputs:
  zr1: {step: {time: 0.1, value: 0.002}}
  zr2: {step: {time: 0.35, value: 0.002}}
output:
  dt: 0.001
  signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, u1, u2]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/designed/half_car_K.yaml
compare: {label: passive, controller: none}
