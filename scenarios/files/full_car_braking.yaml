# Full car (Ch. 7 parameters), passive: the body loads of a 0.5 g stop and a road bump.
# Braking at 0.5 g of the 1600 kg sprung mass with its centre of mass 0.5 m above the pitch
# centre gives a nose-down pitch moment of 1600 * 0.5 * 9.81 * 0.5 = 3924 N m (Ttheta > 0 is
# nose down). It builds up over 0.3 s from t = 0.5 s, is held for 2.5 s and released over
# 0.3 s. At t = 5 s the right-hand wheels cross a 2 cm step at 15 m/s (front at 5.0 s, rear
# l_f + l_r = 2.5 m later, at 5.1667 s), which excites roll and warp.
name: full_car_braking
description: Full car, braking pitch moment then a right-side road step, passive
model: ../../vehicles/models/full_car.urdf
duration: 8.0
inputs:
  Ttheta:
    table: [[0.5, 0], [0.8, 3924], [3.3, 3924], [3.6, 0]]
  zr1: {step: {time: 5.0, value: 0.02}}
  zr3: {step: {time: 5.16667, value: 0.02}}
output:
  dt: 0.005
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, Fr1, Fr2, Fr3, Fr4,
            zs_ddot, ztheta_ddot, zphi_ddot, Ttheta]
solver: {rtol: 1.0e-6, atol: 1.0e-9}
# What `make run` shows. There is no active controller yet: the comparison run is the same
# car with springs half as stiff (kf = kr = 10 kN/m), which dives twice as far; an active run
# will take its place.
label: default (Ch. 7)
compare: {label: soft_springs, parameters: {kf: 10000, kr: 10000}}
plots:
  - {file: pitch_heave.png, signals: [ztheta, zs], title: "Full car braking: pitch and heave"}
  - {file: roll_warp.png, signals: [zphi, D1, D3]}
# Motion exaggerated 5 times about the nominal pose: 0.03-0.07 rad of pitch is invisible at
# true scale. The factor is shown on every frame.
render: {camera: side, fps: 25, size: 1280x480, exaggerate: 5, signals: [ztheta, zs, zphi]}
