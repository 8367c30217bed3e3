# bench_vsim, case 1 (whole process): the 15 s run of bench_full_car / handcoded_full_car as a
# scenario, so `vsim run` of this file and build/bin/handcoded_full_car_run compute the same rows.
# Braking pitch moment, a right-side road step, a roll moment (cornering), an actuator pulse.
name: bench_full_car_15s
description: 7-DOF full car, 15 s, the benchmark's inputs (bench/bench_vsim.cpp, case 1)
model: ../../vehicles/models/full_car.urdf
duration: 15
inputs:
  Ttheta: {table: [[0.5, 0], [0.8, 3924], [3.3, 3924], [3.6, 0]]}
  zr1: {table: [[5.0, 0], [5.0, 0.02]]}
  zr3: {table: [[5.16667, 0], [5.16667, 0.02]]}
  Tphi: {table: [[8.0, 0], [9.0, 2000], [11.0, 2000], [12.0, 0]]}
  u2: {table: [[13.0, 0], [13.0, 0.01], [13.5, 0.01], [13.5, 0]]}
output:
  dt: 0.005
  signals: [zs, ztheta, zphi]
solver: {rtol: 1.0e-6, atol: 1.0e-9}
