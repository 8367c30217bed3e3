# The half car with the controller designed in docs/design-walkthrough.md: K = K1 U2 written by
# vsim design structure / loopshape / compose (controllers/designed/half_car_K.yaml, a copy of
# the walkthrough's half_car_K.yaml); the compare run is the passive twin (controller: none),
# i.e. half_car_load_step.yaml. Inputs: a 500 N heave load at 0.1 s and a 40 N m nose-up
# pitch moment at 1.0 s.
name: half_car_designed_load_step
description: Half car, heave load step then pitch moment step - designed K = K1 U2 vs passive
model: ../../vehicles/models/half_car.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: 500}}
  Fpsi: {step: {time: 1.0, value: 40}}
output:
  dt: 0.001
  signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, u1, u2]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
controller: ../../controllers/designed/half_car_K.yaml
compare: {label: passive, controller: none}
