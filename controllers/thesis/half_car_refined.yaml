# Thesis Ch. 6.4.4: the half car's refined (two-stage) design (controllers.md §5.4).
# Stage 1: K = K1 U2 of Ex. 6.1 (half_car.yaml), Youla parameter Qbar U2 = -(I - K P22)^-1 K.
# Stage 2: K2 on the shaped plant U2,Fpsi P22 (6.22), Youla parameter
#   Qbar1 U2,Fpsi = -(I - K2 U2,Fpsi P22)^-1 K2 U2,Fpsi.
# Final (6.24): Q = Qbar U2 + Qbar1 U2,Fpsi, K = -(I - Q P22)^-1 Q (FLAG C-a: with the minus).
# P22 (u -> y) is the model's own linearisation about its nominal configuration (a `linearised`
# block), not a symbolic formula: it is then exactly the plant the loop closes around, so the
# Youla cancellations are exact to the linearisation's accuracy (docs/controllers.md).
# (I - A B)^-1 A is the `feedback` block {forward: A, back: B}.
# Signals as half_car.yaml (the thesis's own signs).
vsim_controller: 1
name: half_car_refined
description: Ch. 6.4.4 - Ex. 6.1 stage 1 plus the Fpsi stage K2 via the Youla composition Q = Qbar U2 + Qbar1 U2,Fpsi
model: half_car
parameters:
  L: "${l1 + l2}"
inputs: [zs_ddot, zpsi_ddot, D1, D2]
outputs: [u1, u2]
blocks:
  P22:
    linearised: {inputs: [u1, u2], outputs: [zs_ddot, zpsi_ddot, D1, D2]}
  U2:                       # eq. (6.7)
    tf:
      - [ {num: ["${ms*l2/L}"], den: ["${c1}", "${k1}"]},
          {num: ["${Ipsi/L}"],  den: ["${c1}", "${k1}"]}, 1, 0 ]
      - [ {num: ["${ms*l1/L}"], den: ["${c2}", "${k2}"]},
          {num: ["${-Ipsi/L}"], den: ["${c2}", "${k2}"]}, 0, 1 ]
  Kc:                       # eq. (6.11)
    zpk:
      zeros: [-27.94, [-72.56, 73.47], [-72.56, -73.47]]
      poles: [-8.06, [-101.45, 114.65], [-101.45, -114.65]]
      gain: -24.81
  K_stage1: {series: [U2, {diag: [Kc, Kc]}]}
  U2_Fpsi:                  # eq. (6.22): [0, -Ipsi/((c2 s + k2) l2), -(c1 s + k1) l1/((c2 s + k2) l2), 1]
    tf:
      - [ 0, {num: ["${-Ipsi/l2}"], den: ["${c2}", "${k2}"]},
          {num: ["${-c1*l1/l2}", "${-k1*l1/l2}"], den: ["${c2}", "${k2}"]}, 1 ]
  K2:                       # [0.0356; -0.0418] (s + 38.96)(s + 69.35 +- 74.05j)/((s + 23.31)(s + 70.71 +- 76.02j))
    series:
      - {tf: {num: [1, 177.66, 15696.6, 401008], den: [1, 164.73, 14075.4, 251257]}}
      - {gain: [[0.0356], [-0.0418]]}
  minus_I2: {gain: [[-1, 0], [0, -1]]}
  Qbar: {series: [{feedback: {forward: K_stage1, back: P22}}, minus_I2]}
  Qbar1: {series: [{feedback: {forward: {series: [U2_Fpsi, K2]}, back: P22}}, minus_I2]}
  Q: {parallel: [Qbar, Qbar1]}
controller: {series: [{feedback: {forward: Q, back: P22}}, minus_I2]}
