# Squat and dive of the double-wishbone full car (thesis Ch. 8.2 / F.2 geometry and parameters,
# double_wishbone_full_longitudinal.urdf): rear-wheel drive (inboard) at 0.05 g from 0.2 s to
# 1.5 s, then front braking (outboard) at 0.1 g from 1.8 s to 3.5 s, ramped over 0.1 s. The
# car has no forward coordinate: the world takes the longitudinal balance at the CG, as the
# d'Alembert force would (the model file says how). The forces are light because the thesis's
# struts are soft (2 kN/m, no gravity): 0.1 g already moves the front struts 4 cm.
#   squat: ztheta.min (ISO pitch, nose down positive: the drive pitches it nose up);
#   dive:  ztheta.max; D1..D4 are the strut deflections (extension positive).
# With rise_f = -0.035 m the front has 100 % anti-dive (D1 and D2 stay at 0 under braking); with
# rise_r = +0.035 m the rear has 100 % anti-squat. examples/sweeps/double_wishbone_pivot_squat_dive.yaml
# sweeps both.
name: double_wishbone_full_squat_dive
description: Double-wishbone full car, rear drive then front braking (squat and dive)
model: ../../vehicles/models/double_wishbone_full_longitudinal.urdf
duration: 3.5
inputs:
  Fd3: {table: [[0.2, 0], [0.3, 205], [1.4, 205], [1.5, 0]]}
  Fd4: {table: [[0.2, 0], [0.3, 205], [1.4, 205], [1.5, 0]]}
  Fb1: {table: [[1.8, 0], [1.9, -410], [3.5, -410]]}
  Fb2: {table: [[1.8, 0], [1.9, -410], [3.5, -410]]}
output:
  dt: 0.005
  signals: [ztheta, zs, D1, D2, D3, D4, zu1, zu3]
