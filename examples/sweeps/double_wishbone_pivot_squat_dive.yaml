# Squat and dive against the wishbone pivot heights: the double-wishbone full car (thesis
# Ch. 8.2 / F.2) with side-view inclined pin axes, double_wishbone_full_longitudinal.urdf.
# rise_f (rise_r): how much higher the front pivot of each front (rear) wishbone sits than its
# rear pivot, over a pivot spacing of 0.3 m. The case is
# scenarios/files/double_wishbone_full_squat_dive.yaml: rear drive at 0.05 g, then front
# braking at 0.1 g.
#   squat: ztheta.min, the largest nose-up pitch (ISO pitch is nose down positive), during the
#          drive; D3.min, the rear strut's compression;
#   dive:  ztheta.max, the largest nose-down pitch, under braking; D1.min, the front strut's
#          compression.
# 100 % anti-dive is rise_f = -0.035 m and 100 % anti-squat rise_r = +0.035 m (h = 0.35 m,
# L = 3 m: tan(beta) = -+h/L), where D1 and D3 stay at zero; the pitch that remains comes from
# the other axle.
# Run with: vsim sweep examples/sweeps/double_wishbone_pivot_squat_dive.yaml   (docs/sweeps.md)
name: double_wishbone_pivot_squat_dive
description: double-wishbone full car, front x rear pivot rise against squat and dive
scenario: ../../scenarios/files/double_wishbone_full_squat_dive.yaml
parameters:
  rise_f: {range: {from: -0.05, to: 0.02, steps: 8}}
  rise_r: {range: {from: -0.02, to: 0.05, steps: 8}}
combine: grid
metrics: [ztheta.min, ztheta.max, D1.min, D3.min]
plots:
  - file: dw_dive_vs_front_rise.png
    title: "Double wishbone: largest nose-down pitch (dive) against the front pivot rise, one line per rear pivot rise"
    x: rise_f
    y: ztheta.max
    lines: rise_r
  - file: dw_squat_vs_rear_rise.png
    title: "Double wishbone: largest nose-up pitch (squat, ztheta.min) against the rear pivot rise, one line per front pivot rise"
    x: rise_r
    y: ztheta.min
    lines: rise_f
  - kind: carpet
    file: dw_dive_carpet.png
    title: "Double wishbone: dive over the front and rear pivot rises"
    x: rise_f
    lines: rise_r
    y: ztheta.max
