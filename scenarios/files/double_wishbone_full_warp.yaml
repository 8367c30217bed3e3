# Warp: the double-wishbone full car (thesis Ch. 8.2, App. F.2, spec M9) on a diagonal road
# twist, active (controllers/thesis/double_wishbone_full.yaml: Kbp, Kroll and Kwarp = -1 of
# Ch. 8.2.1) against passive (the compare run). zr1 and zr4 (front right, rear left) rise,
# zr2 and zr3 fall, each ramped by 2 mm over 0.25-1.25 s and then held: (zr)warp = 2 mm.
# Kwarp = -1 is chosen (Ch. 8.2.1) so that the closed-loop warp d.c. gain is 1: the wheels
# follow the twist and the body stays level; passive, the wheels follow k_t/(k_s + k_t) of it
# up to the wishbones' motion ratio. Drawn 25 x exaggerated.
# Why 2 mm, not 2 cm (docs/ride.md, "Warp"): the controllers are designed on the linearisation
# about the nominal geometry, where the closed loop is stable but its wheel-hop pairs near
# 10 Hz are barely damped (zeta 0.006). About the static equilibrium of a 2 cm twist the
# wishbone angles have changed enough that one pair is unstable (vsim modes ... --at that
# equilibrium: +1.33 +- 59.6i 1/s, 9.5 Hz): a 2 cm run never settles, its oscillation grows
# (tyre force 2: +-200 N at 1-2 s, +-4 kN at 10 s). Twists up to 2.5 mm settle; 5 mm and more
# grow. At 2 mm the active warp d.c. gain is 1.0006 and the tyre forces return below 1 N.
# Signals: warp, the wheels' warp angle (front axle roll less rear axle roll,
# rho_f/tf - rho_r/tr = (zu)warp (tf + tr)/(tf tr), rho_f = (zu1 - zu2)/2, rho_r = (zu3 - zu4)/2,
# thesis 7.10, 7.14, tf = tr = 1.5 m): the road's is 2 (2 mm)/1.5 m = 2.67 mrad = 0.153 deg;
# roll, the wheels' roll angle, left side up positive as zphi (ISO); zphi the body's roll;
# zu1..zu4 the wheel heights; D1..D4 the strut deflections. The overlay shows the angles in
# degrees.
name: double_wishbone_full_warp
description: Double-wishbone full car (Ch. 8.2), diagonal road twist (warp), active vs passive
model: ../../vehicles/models/double_wishbone_full.urdf
controller: ../../controllers/thesis/double_wishbone_full.yaml
compare: {label: passive, controller: none}
label: active
duration: 4
inputs:
  zr1: {table: [[0.25, 0], [1.25, 0.002]]}
  zr2: {table: [[0.25, 0], [1.25, -0.002]]}
  zr3: {table: [[0.25, 0], [1.25, -0.002]]}
  zr4: {table: [[0.25, 0], [1.25, 0.002]]}
output:
  dt: 0.005
  signals: [warp, roll, zphi, ztheta, zs, D1, D2, D3, D4, zu1, zu2, zu3, zu4, Fr1, Fr2, Fr3, Fr4, u1, u2, u3, u4]
plots:
  - {file: warp.png, signals: [warp, roll, zphi, zu1, zu2], title: "Double-wishbone full car on a road twist: wheels' warp and roll, body roll, wheel heights (zr1, zr2 sides)"}
  - {file: struts.png, signals: [D1, D2, D3, D4], title: "Strut deflections"}
render: {camera: rear, fps: 25, size: 1280x480, exaggerate: 25, angles: deg, signals: [warp, roll, zphi, D1, D2, D3, D4]}
