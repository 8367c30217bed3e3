# Half-car double wishbone, passive: a 100 N downward load step on the body at 0.1 s and a
# 50 N m roll moment step at 1.5 s. The F.1 struts are soft (4 kN/m for a 625 kg body): 100 N
# already lowers the body by a few centimetres; 1 kN would swing the wishbones by ~60 degrees.
name: double_wishbone_half_load_step
description: Double-wishbone half car, body load and roll moment steps
model: ../../vehicles/models/double_wishbone_half.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: -100}}
  Fpsi: {step: {time: 1.5, value: 50}}
output:
  dt: 0.002
  signals: [zs, zpsi, ys, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
