# Half car (thesis Ex. 6.1) with the Ch. 6 active suspension: a 200-sample Monte Carlo of the
# masses and stiffnesses (normal, 5 % standard deviation on the masses and inertia, 10 % on the
# springs and tyres) and the spread of the active car's d.c. gains from the body load Fs to the
# heave zs and the pitch zpsi (the static stiffness the controller gives). Each case is the
# closed loop linearised at equilibrium (`vsim linearise --controller`).
# Run with: vsim sweep examples/sweeps/half_car_monte_carlo.yaml   (docs/sweeps.md)
name: half_car_monte_carlo
description: half car with the thesis Ex. 6.1 controller, 200 random masses and stiffnesses, load d.c. gain spread
linearise:
  model: ../../vehicles/models/half_car.urdf
  inputs: [Fs]
  outputs: [zs, zpsi, D1, D2]
  controller: ../../controllers/thesis/half_car.yaml
parameters:
  ms:   {random: {distribution: normal, mean: 1600, std: 80}}
  Ipsi: {random: {distribution: normal, mean: 1000, std: 50}}
  m1:   {random: {distribution: normal, mean: 100, std: 5}}
  m2:   {random: {distribution: normal, mean: 100, std: 5}}
  k1:   {random: {distribution: normal, mean: 40.0e3, std: 4.0e3}}
  k2:   {random: {distribution: normal, mean: 40.0e3, std: 4.0e3}}
  kt1:  {random: {distribution: normal, mean: 500.0e3, std: 50.0e3}}
  kt2:  {random: {distribution: normal, mean: 500.0e3, std: 50.0e3}}
combine: random
samples: 200
seed: 15
metrics: [dc_gain.zs.Fs, dc_gain.zpsi.Fs, dc_gain.D1.Fs, dc_gain.D2.Fs]
plots:
  - file: load_gain_vs_k1.png
    title: "Half car, active (Ex. 6.1): d.c. gain Fs -> zs of 200 random cars against the front spring"
    x: k1
    y: dc_gain.zs.Fs
  - file: load_gain_vs_ms.png
    title: "Half car, active (Ex. 6.1): d.c. gain Fs -> zs against the sprung mass"
    x: ms
    y: dc_gain.zs.Fs
  - file: pitch_gain_vs_k2.png
    title: "Half car, active (Ex. 6.1): d.c. gain Fs -> zpsi (pitch) against the rear spring"
    x: k2
    y: dc_gain.zpsi.Fs
