# Half-car double wishbone, passive: a 1 kN downward load step on the body at 0.1 s and a
# 500 N m roll moment step at 1.5 s.
name: double_wishbone_half_load_step
description: Double-wishbone half car, body load and roll moment steps
model: ../../vehicles/models/double_wishbone_half.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: -1000}}
  Fpsi: {step: {time: 1.5, value: 500}}
output:
  dt: 0.002
  signals: [zs, zpsi, ys, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
