# Thesis Ch. 8.2: the full-car double wishbone's numerical structures (8.4), (8.7) with the
# controllers Kbp (8.6), Kroll (8.8) and Kwarp = -1 (8.2.1); u = f5 f4 K f3 f2 f1 y with f1, f2,
# f4, f5 of Ch. 7 (controllers.md §9, §6.5).
# The structures and controllers are in the listing F.2 conventions: y_L = [zs_ddot (down),
# ztheta_ddot (ISO pitch), zphi_ddot (ISO roll), D1..D4 (extension)], corners 1 RF, 2 LF, 3 RR,
# 4 LR, and U_L enters the strut law as E = gamma U_L. Mapped onto double_wishbone_full.urdf's
# signals (docs/controllers.md): zs_ddot is up positive (y_L = diag(-1, 1, ..., 1) y), ztheta and
# zphi are the same ISO angles, and vsim's actuator extension is e = -E, so u = -U_L.
# The half tracks of Lf2 are not stated (FLAG C-e): tf = tr = 1.5 m (the wheel contacts); with
# tf = tr the warp channel does not depend on the choice, the roll channel's printed 0.0423 is
# kept as printed (docs/decisions.md).
vsim_controller: 1
name: double_wishbone_full
description: Ch. 8.2 - numerical f3 (8.4, 8.7), Kbp (8.6), Kroll (8.8), Kwarp = -1, listing signs mapped to the model's ISO signals
model: double_wishbone_full
parameters:
  tf: 1.5
  tr: 1.5
  T: "${tf + tr}"
inputs: [zs_ddot, ztheta_ddot, zphi_ddot, D1, D2, D3, D4]
outputs: [u1, u2, u3, u4]
blocks:
  to_listing:
    gain:
      - [-1, 0, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 0, 1]
  f1:                       # diag(1, 1, 1, Lf1) (7.10)
    gain:
      - [1, 0, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 0.5, 0.5, 0, 0]
      - [0, 0, 0, 0, 0, 0.5, 0.5]
      - [0, 0, 0, 0.5, -0.5, 0, 0]
      - [0, 0, 0, 0, 0, 0.5, -0.5]
  f2:                       # diag(1, -1, 1, 1, 1, Lf2) (7.14)
    gain:
      - [1, 0, 0, 0, 0, 0, 0]
      - [0, -1, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 0, "${tr/T}", "${-tf/T}"]
      - [0, 0, 0, 0, 0, "${1/T}", "${1/T}"]
  f3:                       # (9.3): d1 = s + 3.2671, d2 = s + 3.1728; roll (8.7)
    tf:
      - [ {num: [0.239], den: [1, 3.2671]}, {num: [-0.0685], den: [1, 3.2671]}, 0,
          -1, {num: [0.008], den: [1, 3.2671]}, 0, 0 ]
      - [ {num: [0.234], den: [1, 3.1728]}, {num: [0.0673], den: [1, 3.1728]}, 0,
          {num: [0.008], den: [1, 3.1728]}, -1, 0, 0 ]
      - [ 0, 0, 0, 0, 0, 1, 0 ]
      - [ 0, 0, {num: [0.0423], den: [1, 3.31]}, 0, 0, 0, -1 ]
  Kbp11:                    # (8.6)
    zpk: {zeros: [-16.47, [-40.96, 50.04], [-40.96, -50.04]],
          poles: [-1.92, [-56.46, 92.79], [-56.46, -92.79]], gain: -29.70}
  Kbp22:
    zpk: {zeros: [-15.98, [-40.79, 46.39], [-40.79, -46.39]],
          poles: [-1.92, [-54.94, 89.42], [-54.94, -89.42]], gain: -29.71}
  Kwarp: {gain: -1}         # (8.2.1)
  Kroll:                    # (8.8)
    zpk: {zeros: [-16.50, [-41.88, 52.25], [-41.88, -52.25]],
          poles: [-1.92, [-57.49, 94.43], [-57.49, -94.43]], gain: -28.46}
  f4:                       # diag(1, 1, Lf2^-1)
    gain:
      - [1, 0, 0, 0]
      - [0, 1, 0, 0]
      - [0, 0, 1, "${tf}"]
      - [0, 0, -1, "${tr}"]
  f5:                       # Lf1^-1
    gain:
      - [1, 0, 1, 0]
      - [1, 0, -1, 0]
      - [0, 1, 0, 1]
      - [0, 1, 0, -1]
  to_model:
    gain: [[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0], [0, 0, 0, -1]]
controller: {series: [to_listing, f1, f2, f3, {diag: [Kbp11, Kbp22, Kwarp, Kroll]}, f4, f5, to_model]}
