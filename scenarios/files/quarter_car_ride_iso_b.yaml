# Ride on a random road (docs/ride.md): the quarter car at 20 m/s on ISO 8608 class B,
# active (controllers/thesis/quarter_car_hinf.yaml) against passive (the compare run).
name: quarter_car_ride_iso_b
description: Quarter car on ISO 8608 class B at 20 m/s - active (quarter_car_hinf) vs passive
model: ../../vehicles/models/quarter_car.urdf
duration: 30
road: {speed: 20, iso8608: {class: B, seed: 1}}
metrics: {from: 5}
output: {dt: 0.002, signals: [zs, zu, D, Fr, zs_ddot, zr, u]}
controller: ../../controllers/thesis/quarter_car_hinf.yaml
label: active
compare: {label: passive, controller: none}
plots:
  - {file: ride.png, signals: [zs_ddot, D, Fr, zr], title: "Quarter car, ISO B, 20 m/s (active solid, passive dashed)"}
  - {file: ride_psd.png, kind: psd, signals: [zs_ddot], title: "Quarter car, ISO B, 20 m/s: PSD of body acceleration from t = 5 s"}
