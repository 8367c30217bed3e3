# A speed bump (docs/ride.md): the half car at 8 m/s over a 75 mm high, 3.7 m long cosine
# hump 2 m ahead of the front wheel; active (controllers/thesis/half_car.yaml) against passive.
name: half_car_speed_bump
description: Half car over a 75 mm speed bump at 8 m/s - active (half_car) vs passive
model: ../../vehicles/models/half_car.urdf
duration: 3
road:
  speed: 8
  events:
    - bump: {at: 2, height: 0.075, length: 3.7, shape: cosine}
output: {dt: 0.001, signals: [zs, zpsi, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, zr1, zr2, u1, u2]}
controller: ../../controllers/thesis/half_car.yaml
label: active
compare: {label: passive, controller: none}
plots:
  - {file: bump.png, signals: [zr1, zr2, zs, zpsi, zs_ddot, D1, D2], title: "Half car over a speed bump at 8 m/s (active solid, passive dashed)"}
  # The PSD of a transient: how the run's mean square spreads over frequency (two 2 s Hann
  # segments, 0.5 Hz apart), not a stationary estimate.
  - {file: bump_psd.png, kind: psd, signals: [zs_ddot, zpsi_ddot], segment: 2, title: "Half car over a speed bump at 8 m/s: PSD of body accelerations"}
