# Quarter car on ISO 8608 class C at 20 m/s: a spring x damper grid, comfort against road
# holding, passive against the thesis H-infinity controller (Ch. 5). Each case is `vsim ride`
# (the linear model, the road PSD integrated through its frequency responses; docs/ride.md).
#   comfort:       zs_ddot.rms_wk, the ISO 2631-1 Wk-weighted RMS body acceleration, m/s^2;
#   road holding:  Fr.rms, the RMS dynamic tyre load (the tyre force about its static value), N;
#   working space: D.rms, the RMS suspension deflection, m.
# Run with: vsim sweep examples/sweeps/quarter_car_ks_cs_iso_c.yaml   (docs/sweeps.md)
name: quarter_car_ks_cs_iso_c
description: quarter car, ks x cs on ISO 8608 class C at 20 m/s, passive vs the thesis H-infinity controller
ride:
  model: ../../vehicles/models/quarter_car.urdf
  road: iso8608:C
  speed: 20
  outputs: [zs_ddot, Fr, D]
parameters:
  ks: {log_range: {from: 8.0e3, to: 40.0e3, steps: 6}}
  cs: {log_range: {from: 1.0e3, to: 8.0e3, steps: 8}}
combine: grid
controllers: [none, ../../controllers/thesis/quarter_car_hinf.yaml]
plots:
  - kind: tradeoff
    file: comfort_vs_road_holding.png
    title: "Quarter car, ISO C at 20 m/s: comfort against road holding (48 ks x cs, passive and H-infinity)"
    x: zs_ddot.rms_wk
    y: Fr.rms
    lines: controller
  - file: comfort_vs_cs.png
    title: "Quarter car, ISO C at 20 m/s: weighted body acceleration against damping, one line per spring (passive and H-infinity)"
    x: cs
    y: zs_ddot.rms_wk
    lines: ks
    log_x: true
  - kind: carpet
    file: road_holding_carpet.png
    title: "Quarter car, ISO C at 20 m/s: RMS dynamic tyre load over ks and cs"
    x: ks
    lines: cs
    y: Fr.rms
