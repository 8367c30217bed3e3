# bench_vsim, case 3: double-wishbone half car (Ch. 8.1 / F.1), passive, default tolerances,
# 10 s of road bumps (1 cm, right then left) and body load / roll moment steps. There is no
# thesis controller for this model (controllers/thesis/ has none), so no active twin.
name: bench_dw_half_bumps_loads
description: Double-wishbone half car, road bumps and load steps, passive (benchmark)
model: ../../vehicles/models/double_wishbone_half.urdf
duration: 10
inputs:
  zr1: {table: [[1.0, 0], [1.05, 0.01], [1.15, 0.01], [1.2, 0]]}
  zr2: {table: [[3.0, 0], [3.05, 0.01], [3.15, 0.01], [3.2, 0]]}
  Fs: {step: {time: 5.0, value: -100}}
  Fpsi: {step: {time: 7.5, value: 50}}
output:
  dt: 0.002
  signals: [zs, zpsi, ys, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot]
