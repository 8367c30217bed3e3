# Warp: the linear full car (thesis Ch. 7, spec M5) on a diagonal road twist, active (the Ch. 7
# controller controllers/thesis/full_car.yaml, Fig. 7.4) against passive (the compare run).
# The road under the front right and rear left wheels (zr1, zr4) rises and under the front
# left and rear right (zr2, zr3) falls, each ramped by 3 cm over 0.25-1.25 s and then held: the
# unit warp road zr = [1, -1, -1, 1] of spec scenarios.md section 7 scaled by 3 cm, so the road
# warp (zr)warp = (tr rho_f - tf rho_r)/(tf + tr) is 3 cm.
# The Ch. 7.3.3 design goal: the closed-loop warp d.c. gain (zr)warp -> (zu)warp is 1, so at
# rest the wheels follow the twist (zu_warp -> 3 cm, no tyre-load change: no chassis twist) and
# the body stays level; the passive car's wheels follow only kt/(ks + kt) = 0.926 of it (warp
# quarter car, models.md M5), so the tyres of one diagonal unload.
# Signals: warp, the wheels' warp angle (front axle roll less rear axle roll,
# rho_f/tf - rho_r/tr = (zu)warp (tf + tr)/(tf tr), rho_f = (zu1 - zu2)/2, rho_r = (zu3 - zu4)/2,
# thesis 7.10, 7.14): the road's is (3 cm)/0.75 m + (3 cm)/0.75 m = 0.08 rad = 4.58 deg;
# roll, the wheels' roll angle (rho_f + rho_r)/(tf + tr); zphi the body's roll; zu1..zu4 the
# wheel heights; D1..D4 the strut deflections. The overlay shows the angles in degrees.
name: full_car_warp
description: Linear full car (Ch. 7), diagonal road twist (warp), active vs passive
model: ../../vehicles/models/full_car.urdf
controller: ../../controllers/thesis/full_car.yaml
compare: {label: passive, controller: none}
label: active
duration: 4
inputs:
  zr1: {table: [[0.25, 0], [1.25, 0.03]]}
  zr2: {table: [[0.25, 0], [1.25, -0.03]]}
  zr3: {table: [[0.25, 0], [1.25, -0.03]]}
  zr4: {table: [[0.25, 0], [1.25, 0.03]]}
output:
  dt: 0.005
  signals: [warp, roll, zphi, ztheta, zs, D1, D2, D3, D4, zu1, zu2, zu3, zu4, Fr1, Fr2, Fr3, Fr4, u1, u2, u3, u4, zr1, zr2]
plots:
  - {file: warp.png, signals: [warp, roll, zphi, zu1, zu2], title: "Full car on a road twist: wheels' warp and roll, body roll, wheel heights (zr1, zr2 sides), active vs passive"}
  - {file: struts.png, signals: [D1, D2, D3, D4], title: "Strut deflections"}
# Seen from behind, the wheels twist with the road while the active body stays level.
render: {camera: rear, fps: 25, size: 1280x480, exaggerate: 3, angles: deg, signals: [warp, roll, zphi, D1, D2, D3, D4]}
