# Ride on a random road (docs/ride.md): the quarter car at 20 m/s on ISO 8608 class C with the
# sky-hook plug-in (examples/plugins/skyhook), which does change the road response, against
# passive. The thesis controllers leave the road response as it is (quarter_car_ride_iso_c).
name: quarter_car_ride_skyhook
description: Quarter car on ISO 8608 class C at 20 m/s - sky-hook plug-in vs passive
model: ../../vehicles/models/quarter_car.urdf
duration: 30
road: {speed: 20, iso8608: {class: C, seed: 1}}
metrics: {from: 5}
output: {dt: 0.002, signals: [zs, zu, D, Fr, zs_ddot, zr, u]}
controller: ../../examples/plugins/skyhook/quarter_car_skyhook.yaml
label: skyhook
compare: {label: passive, controller: none}
plots:
  - {file: ride.png, signals: [zs_ddot, D, Fr, u], title: "Quarter car, ISO C, 20 m/s (sky-hook solid, passive dashed)"}
  - {file: ride_psd.png, kind: psd, signals: [zs_ddot], title: "Quarter car, ISO C, 20 m/s: PSD of body acceleration from t = 5 s (sky-hook solid, passive dashed)"}
