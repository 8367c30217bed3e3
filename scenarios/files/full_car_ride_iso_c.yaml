# Ride on a random road (docs/ride.md): the full car at 20 m/s on ISO 8608 class C, left and
# right wheels on independent tracks, the rears on the fronts' tracks 0.125 s later; active
# (controllers/thesis/full_car.yaml) against passive (the compare run).
name: full_car_ride_iso_c
description: Full car on ISO 8608 class C at 20 m/s - active (full_car) vs passive
model: ../../vehicles/models/full_car.urdf
duration: 30
road: {speed: 20, iso8608: {class: C, seed: 1}}
metrics: {from: 5}
output:
  dt: 0.002
  signals: [zs, ztheta, zphi, D1, D2, D3, D4, Fr1, Fr2, Fr3, Fr4, zs_ddot, ztheta_ddot, zphi_ddot,
            zr1, zr2, zr3, zr4, u1, u2, u3, u4]
controller: ../../controllers/thesis/full_car.yaml
label: active
compare: {label: passive, controller: none}
plots:
  - {file: ride.png, signals: [zs_ddot, ztheta_ddot, zphi_ddot, D1, Fr1], title: "Full car, ISO C, 20 m/s (active solid, passive dashed)"}
  - {file: ride_psd.png, kind: psd, signals: [zs_ddot, ztheta_ddot, zphi_ddot], title: "Full car, ISO C, 20 m/s: PSD of body accelerations from t = 5 s"}
