# bench_vsim, case 3: double-wishbone full car (Ch. 8.2 / F.2), passive, default tolerances,
# 10 s of road bumps (1 cm, 0.1 s flat top, front then rear as if driven over) and pitch / roll
# moment steps, with the thesis controller controllers/thesis/double_wishbone_full.yaml.
name: bench_dw_full_bumps_loads_active
description: Double-wishbone full car, road bumps and load steps, thesis controller (benchmark)
model: ../../vehicles/models/double_wishbone_full.urdf
duration: 10
inputs:
  zr1: {table: [[1.0, 0], [1.05, 0.01], [1.15, 0.01], [1.2, 0]]}
  zr3: {table: [[1.2, 0], [1.25, 0.01], [1.35, 0.01], [1.4, 0]]}
  zr2: {table: [[3.0, 0], [3.05, 0.01], [3.15, 0.01], [3.2, 0]]}
  zr4: {table: [[3.2, 0], [3.25, 0.01], [3.35, 0.01], [3.4, 0]]}
  Ttheta: {step: {time: 5.0, value: 500}}
  Tphi: {step: {time: 7.5, value: 300}}
output:
  dt: 0.002
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, zs_ddot, ztheta_ddot, zphi_ddot, u1, u2, u3, u4]
controller: ../../controllers/thesis/double_wishbone_full.yaml
