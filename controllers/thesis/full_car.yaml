# Thesis Ch. 7 (Fig. 7.4): u = f5 f4 K f3 f2 f1 y with K = diag(Kbp, Kwarp, Kroll),
# Kbp = diag(Kc, Kc), Kroll = Kc (eq. 6.11), Kwarp of eq. (7.27) (controllers.md §6).
# y = [zs_ddot, ztheta_ddot, zphi_ddot, D1, D2, D3, D4], u = [u1, u2, u3, u4].
# Signs: full_car.urdf's zs (up), ztheta (nose down, = theta_ISO), zphi (right side up,
# = -phi_ISO), D_i (extension positive; corners 1 FR, 2 FL, 3 RR, 4 RL as in E.1) and u_i
# (positive lengthens) are the thesis's linear-model signals, so f1...f5 apply unchanged.
vsim_controller: 1
name: full_car
description: Ch. 7 - f5 f4 diag(Kc, Kc, Kwarp, Kc) f3 f2 f1 (Fig. 7.4), Kc of (6.11), Kwarp of (7.27)
model: full_car
parameters:
  L: "${lf + lr}"
  T: "${tf + tr}"
inputs: [zs_ddot, ztheta_ddot, zphi_ddot, D1, D2, D3, D4]
outputs: [u1, u2, u3, u4]
blocks:
  f1:                       # diag(1, 1, 1, Lf1): D1..D4 -> Dbf, Dbr, Drho_f, Drho_r (7.10)
    gain:
      - [1, 0, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 0.5, 0.5, 0, 0]
      - [0, 0, 0, 0, 0, 0.5, 0.5]
      - [0, 0, 0, 0.5, -0.5, 0, 0]
      - [0, 0, 0, 0, 0, 0.5, -0.5]
  f2:                       # diag(1, -1, 1, 1, 1, Lf2): -> [.., -ztheta_ddot, .., Dwarp, Droll] (7.14)
    gain:
      - [1, 0, 0, 0, 0, 0, 0]
      - [0, -1, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 0, "${tr/T}", "${-tf/T}"]
      - [0, 0, 0, 0, 0, "${1/T}", "${1/T}"]
  f3:                       # bounce/pitch U2 (7.18), warp, roll U2 (7.20)
    tf:
      - [ {num: ["${ms*lr/(2*L)}"], den: ["${cf}", "${kf}"]},
          {num: ["${Itheta/(2*L)}"], den: ["${cf}", "${kf}"]}, 0, 1, 0, 0, 0 ]
      - [ {num: ["${ms*lf/(2*L)}"], den: ["${cr}", "${kr}"]},
          {num: ["${-Itheta/(2*L)}"], den: ["${cr}", "${kr}"]}, 0, 0, 1, 0, 0 ]
      - [ 0, 0, 0, 0, 0, 1, 0 ]
      - [ 0, 0, {num: ["${Iphi/(2*tf*T)}"], den: ["${cf}", "${kf}"]}, 0, 0, 0, 1 ]
  Kc:                       # eq. (6.11)
    zpk:
      zeros: [-27.94, [-72.56, 73.47], [-72.56, -73.47]]
      poles: [-8.06, [-101.45, 114.65], [-101.45, -114.65]]
      gain: -24.81
  Kwarp:                    # eq. (7.27): (-0.1036 s + 1)/(s/300 + 1), Kwarp(0) = 1
    tf: {num: [-0.1036, 1], den: ["${1/300}", 1]}
  f4:                       # diag(1, 1, Lf2^-1): [ubf, ubr, uwarp, uroll] -> [ubf, ubr, urho_f, urho_r]
    gain:
      - [1, 0, 0, 0]
      - [0, 1, 0, 0]
      - [0, 0, 1, "${tf}"]
      - [0, 0, -1, "${tr}"]
  f5:                       # Lf1^-1: -> u1..u4
    gain:
      - [1, 0, 1, 0]
      - [1, 0, -1, 0]
      - [0, 1, 0, 1]
      - [0, 1, 0, -1]
controller: {series: [f1, f2, f3, {diag: [Kc, Kc, Kwarp, Kc]}, f4, f5]}
