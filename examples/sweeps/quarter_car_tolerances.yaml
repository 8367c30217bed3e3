# Quarter car tolerance study: 50 Latin-hypercube samples of the masses and stiffnesses, the
# static compliance (d.c. gain from the body load Fs to zs) and the two modes of each.
# Run with: vsim sweep examples/sweeps/quarter_car_tolerances.yaml
name: quarter_car_tolerances
linearise:
  model: ../../vehicles/models/quarter_car.urdf
  inputs: [Fs]
  outputs: [zs, zu]
parameters:
  ms: {random: {distribution: normal, mean: 250, std: 10}}
  mu: {random: {distribution: uniform, from: 32, to: 38}}
  ks: {random: {distribution: lognormal, mu: 9.39266, sigma: 0.05}}   # median 12 kN/m
  kt: {range: {from: 140.0e3, to: 160.0e3}}
combine: latin_hypercube
samples: 50
seed: 2026
