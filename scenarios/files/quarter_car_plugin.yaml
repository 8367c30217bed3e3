# Quarter car (Ex. 5.1 parameters) with the sky-hook C plug-in in the loop, 1 cm road step,
# beside the passive car. Build the plug-ins first (they are part of the default build).
name: quarter_car_plugin
description: Quarter car, 1 cm road step, sky-hook plug-in vs passive
model: ../../vehicles/models/quarter_car.urdf
controller: ../../examples/plugins/skyhook/quarter_car_skyhook.yaml
duration: 3.0
inputs:
  zr: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.001
  signals: [zs, zu, D, zs_dot, zs_ddot, u, e, zr]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
label: skyhook
compare: {label: passive, controller: none}
plots:
  - {file: skyhook.png, signals: [zs, zs_ddot, u], title: "Sky-hook plug-in vs passive, road step"}
