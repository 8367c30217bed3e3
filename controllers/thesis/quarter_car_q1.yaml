# Thesis Ex. 5.1(a): constant Youla parameter Q1 (controllers.md §4.2). K = K1 U2 with
#   K1 = -(1 - Q1 U2 P22)^-1 Q1,  U2 P22 = ks gamma/(cs s + ks),  gamma = wn^2/(s^2 + 2 delta wn s + wn^2),
# so K1 = -Q1 (cs s + ks)(s^2 + 2 delta wn s + wn^2) / ((cs s + ks)(s^2 + 2 delta wn s + wn^2) - Q1 ks wn^2),
# multiplied out below in the model's parameters. The steady-state load response is
# T_Fs->zs(0) = (ks + kt - Q1 kt)/(ks kt); Q1 = (ks + kt)/kt makes it zero, its smallest
# magnitude (derivation: docs/controllers.md). Signals as in quarter_car_hinf.yaml.
vsim_controller: 1
name: quarter_car_q1
description: Ex. 5.1(a) - constant Q1 = (ks + kt)/kt (zero static load deflection), K = -(1 - Q1 U2 P22)^-1 Q1 U2
model: quarter_car
parameters:
  Q1: "${(ks + kt)/kt}"
  c1: "${ks + 2*delta*wn*cs}"           # (cs s + ks)(s^2 + 2 delta wn s + wn^2) = cs s^3 + c1 s^2 + c2 s + c3
  c2: "${cs*wn^2 + 2*delta*wn*ks}"
  c3: "${ks*wn^2}"
inputs: [zs_ddot, D]
outputs: [u]
blocks:
  U2:
    tf:
      - [ {num: ["${ms}"], den: ["${cs}", "${ks}"]}, 1 ]
  K1:
    tf:
      - [ {num: ["${-Q1*cs}", "${-Q1*c1}", "${-Q1*c2}", "${-Q1*c3}"],
           den: ["${cs}", "${c1}", "${c2}", "${c3 - Q1*ks*wn^2}"]} ]
controller: {series: [U2, K1]}
