# Full car (Ch. 7 parameters), passive: small heave, pitch and roll load steps (|angles| below
# 1e-3 rad) for comparison with the linear equations 7.1-7.9.
name: full_car_load_step
description: Full car, heave, pitch and roll load steps, passive
model: ../../vehicles/models/full_car.urdf
duration: 3.0
inputs:
  Fs: {step: {time: 0.1, value: 500}}
  Ttheta: {step: {time: 0.6, value: 40}}
  Tphi: {step: {time: 1.2, value: 25}}
output:
  dt: 0.001
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, Fr1, Fr2, Fr3, Fr4,
            zs_ddot, ztheta_ddot, zphi_ddot]
solver: {rtol: 1.0e-10, atol: 1.0e-12}
