# Quarter car with the sampled PI plug-in (500 Hz, zero-order hold) levelling the ride height
# against a 1 kN load step, beside the passive car.
name: quarter_car_plugin_sampled
description: Quarter car, 1 kN load step at t = 0.1 s, sampled PI levelling vs passive
model: ../../vehicles/models/quarter_car.urdf
controller: ../../examples/plugins/sampled_pi/quarter_car_levelling.yaml
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: -1000}}
output:
  dt: 0.0005
  signals: [zs, D, u, e, Fs]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
label: levelling
compare: {label: passive, controller: none}
plots:
  - {file: levelling.png, signals: [D, u], title: "Sampled PI levelling (500 Hz) vs passive"}
