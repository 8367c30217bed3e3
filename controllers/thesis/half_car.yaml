# Thesis Ex. 6.1: the half car's U2 of eq. (6.7) with K1 = diag(Kc, Kc), Kc of eq. (6.11)
# (controllers.md §5.1, §5.2). y = [zs_ddot, zpsi_ddot, D1, D2], u = [u1, u2].
# Signs: half_car.urdf's zs (up), zpsi (nose up, = -theta_ISO), D1 = zs + l1 zpsi - zu1,
# D2 = zs - l2 zpsi - zu2 (extension positive) and u (positive lengthens) are the thesis's
# own, so (6.7) applies unchanged (docs/controllers.md).
vsim_controller: 1
name: half_car
description: Ex. 6.1 - U2 of eq. (6.7) followed by K1 = diag(Kc, Kc), Kc of eq. (6.11)
model: half_car
parameters:
  L: "${l1 + l2}"
inputs: [zs_ddot, zpsi_ddot, D1, D2]
outputs: [u1, u2]
blocks:
  U2:                       # eq. (6.7): each row a strut deflection plus filtered accelerations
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
controller: {series: [U2, {diag: [Kc, Kc]}]}
