# Quarter car (Ex. 5.1), 1 cm road step: a ks x cs grid, passive against the thesis H-infinity
# controller. Comfort (rms sprung-mass acceleration) against road holding (peak tyre force
# change). Run with: vsim sweep examples/sweeps/quarter_car_ks_cs_road_step.yaml
name: quarter_car_ks_cs_road_step
description: ks x cs grid on the 1 cm road step, passive and quarter_car_hinf
scenario: ../../scenarios/files/quarter_car_road_step.yaml
parameters:
  ks: {values: [8.0e3, 12.0e3, 20.0e3]}
  cs: {log_range: {from: 2.0e3, to: 8.0e3, steps: 3}}
combine: grid
controllers: [none, ../../controllers/thesis/quarter_car_hinf.yaml]
metrics: [zs_ddot.rms, zs_ddot.peak_abs, Fr.peak_abs, D.min, D.max]
