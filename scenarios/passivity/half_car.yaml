# Thesis Fig. 2.5 (Ch. 2.3): the half car, hard to heave and pitch loads, soft to the road.
name: half_car
model: ../../vehicles/models/half_car.urdf
hard: hard
soft: soft
load_ports:
  - {force: Fs, displacement: zs}
  - {force: Fpsi, displacement: zpsi}
road_ports:
  - {force: Fr1, road: zr1}
  - {force: Fr2, road: zr2}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
