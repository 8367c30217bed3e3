# Thesis Fig. 2.7 (Ch. 2.4): the full car, hard to heave, roll and pitch loads (the thesis's
# order zs, zphi, ztheta), soft to the road.
name: full_car
model: ../../vehicles/models/full_car.urdf
hard: hard
soft: soft
load_ports:
  - {force: Fs, displacement: zs}
  - {force: Tphi, displacement: zphi}
  - {force: Ttheta, displacement: ztheta}
road_ports:
  - {force: Fr1, road: zr1}
  - {force: Fr2, road: zr2}
  - {force: Fr3, road: zr3}
  - {force: Fr4, road: zr4}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
