# bench_vsim, case 4: the E.1 full car (full_car_nonlinear.urdf, Magic Formula tyres with
# vertical springs and preloads, gravity), passive, default tolerances: 10 s of driving (the
# Fig. 7.7 drive torque, 1 s ramp, held to 6 s, so the tyres roll), road bumps (1 cm, front
# then rear) and pitch / roll moment steps. The active twin is e1_bumps_loads_active.yaml.
name: bench_e1_bumps_loads
description: E.1 full car, MF tyres, drive, road bumps and load steps, passive (benchmark)
model: ../../vehicles/models/full_car_nonlinear.urdf
duration: 10
initial:
  velocities: {x: 1.5e-3, spin1: 5.0e-3, spin2: 5.0e-3, spin3: 5.0e-3, spin4: 5.0e-3}
inputs:
  drive1: {table: [[0, 0], [1, 1000], [6, 1000], [6, 0]]}
  drive2: {table: [[0, 0], [1, 1000], [6, 1000], [6, 0]]}
  zr1: {table: [[2.0, 0], [2.05, 0.01], [2.15, 0.01], [2.2, 0]]}
  zr2: {table: [[2.0, 0], [2.05, 0.01], [2.15, 0.01], [2.2, 0]]}
  zr3: {table: [[2.4, 0], [2.45, 0.01], [2.55, 0.01], [2.6, 0]]}
  zr4: {table: [[2.4, 0], [2.45, 0.01], [2.55, 0.01], [2.6, 0]]}
  Ttheta: {step: {time: 7.0, value: 500}}
  Tphi: {step: {time: 8.5, value: 300}}
output:
  dt: 0.01
  signals: [v_forward, x, ztheta, zs, zphi, D1, D2, D3, D4, Fx1, Fx3, Fz1, Fz3, slip1, slip3, spin1, spin3, x_ddot]
