# Ride on a random road (docs/ride.md): the half car at 20 m/s on ISO 8608 class B (the rear
# wheel on the front's track, 2.5 m / 20 m/s = 0.125 s later), active
# (controllers/thesis/half_car.yaml) against passive (the compare run).
name: half_car_ride_iso_b
description: Half car on ISO 8608 class B at 20 m/s - active (half_car) vs passive
model: ../../vehicles/models/half_car.urdf
duration: 30
road: {speed: 20, iso8608: {class: B, seed: 1}}
metrics: {from: 5}
output: {dt: 0.002, signals: [zs, zpsi, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot, zr1, zr2, u1, u2]}
controller: ../../controllers/thesis/half_car.yaml
label: active
compare: {label: passive, controller: none}
plots:
  - {file: ride.png, signals: [zs_ddot, zpsi_ddot, D1, Fr1], title: "Half car, ISO B, 20 m/s (active solid, passive dashed)"}
  - {file: ride_psd.png, kind: psd, signals: [zs_ddot, zpsi_ddot], title: "Half car, ISO B, 20 m/s: PSD of body accelerations from t = 5 s"}
