# Warp: the double-wishbone full car (thesis Ch. 8.2, App. F.2, spec M9) on a diagonal road
# twist, active (controllers/thesis/double_wishbone_full.yaml: Kbp, Kroll and Kwarp = -1 of
# Ch. 8.2.1) against passive (the compare run). zr1 and zr4 (front right, rear left) rise,
# zr2 and zr3 fall, each ramped by 2 cm over 0.5-1.5 s and then held: (zr)warp = 2 cm.
# Kwarp = -1 is chosen (Ch. 8.2.1) so that the closed-loop warp d.c. gain is 1: the wheels
# follow the twist and the body stays level; passive, the wheels follow k_t/(k_s + k_t) of it
# up to the wishbones' motion ratio.
# Signals: warp (rad) and zu_warp (m) as in double_wishbone_full.urdf (positive for this
# road), zphi the body's ISO roll, D1..D4 the strut deflections.
name: double_wishbone_full_warp
description: Double-wishbone full car (Ch. 8.2), diagonal road twist (warp), active vs passive
model: ../../vehicles/models/double_wishbone_full.urdf
controller: ../../controllers/thesis/double_wishbone_full.yaml
compare: {label: passive, controller: none}
label: active
duration: 4
inputs:
  zr1: {table: [[0.5, 0], [1.5, 0.02]]}
  zr2: {table: [[0.5, 0], [1.5, -0.02]]}
  zr3: {table: [[0.5, 0], [1.5, -0.02]]}
  zr4: {table: [[0.5, 0], [1.5, 0.02]]}
output:
  dt: 0.005
  signals: [warp, zu_warp, zphi, ztheta, zs, D1, D2, D3, D4, zu1, zu2, zu3, zu4, Fr1, Fr2, Fr3, Fr4, u1, u2, u3, u4]
plots:
  - {file: warp.png, signals: [warp, zu_warp, zphi], title: "Double-wishbone full car on a road twist: axle warp, (zu)warp and body roll"}
  - {file: struts.png, signals: [D1, D2, D3, D4], title: "Strut deflections"}
render: {camera: rear, fps: 25, size: 1280x480, exaggerate: 3, signals: [warp, zphi, D1, D2, D3, D4]}
