# Thesis Ex. 5.1(b): the H-infinity loop-shaping controller of the quarter car (controllers.md
# §4.1, §4.3). y = [zs_ddot, D] (Table 5.1 row 1), u = the actuator command of the strut.
# Signs: the model's zs_ddot (up positive), D = zs - zu (extension positive) and u (positive
# lengthens the actuator, e = zs - za = gamma u) are the thesis's own (docs/controllers.md).
vsim_controller: 1
name: quarter_car_hinf
description: Ex. 5.1(b) - U2 = [ms/(cs s + ks), 1] (Table 5.1 row 1) followed by the H-infinity K1 (3rd order)
model: quarter_car
inputs: [zs_ddot, D]
outputs: [u]
blocks:
  U2:                       # w = ms/(cs s + ks) zs_ddot + D   (Fig. 5.2)
    tf:
      - [ {num: ["${ms}"], den: ["${cs}", "${ks}"]}, 1 ]
  K1:                       # -23.87 (s + 25.37)(s + 72.55 +- 75.70j) / ((s + 8.10)(s + 92.22 +- 108.18j))
    zpk:
      zeros: [-25.37, [-72.55, 75.70], [-72.55, -75.70]]
      poles: [-8.10, [-92.22, 108.18], [-92.22, -108.18]]
      gain: -23.87
controller: {series: [U2, K1]}
