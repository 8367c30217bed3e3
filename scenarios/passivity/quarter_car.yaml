# Thesis Fig. 2.3 (Ch. 2.2): the quarter car, hard to the load, soft to the road.
name: quarter_car
model: ../../vehicles/models/quarter_car.urdf
hard: hard
soft: soft
load_ports:
  - {force: Fs, displacement: zs}
road_ports:
  - {force: Fr, road: zr}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
