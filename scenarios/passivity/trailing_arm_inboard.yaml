# Thesis Fig. 3.8 for acceleration or inboard brakes (analysis.md §2.4): the torque reactions act
# on the body, so the torque ports pair T_i with the wheel's rotation relative to the body
# (phi_i - phi3).
name: trailing_arm_inboard
model: ../../vehicles/models/trailing_arm.urdf
hard: passivity_hard
soft: passivity_soft
load_ports:
  - {force: Fs, displacement: zs}
  - {force: Ts, displacement: phi3}
  - {force: T1, displacement: phi1_body}
  - {force: T2, displacement: phi2_body}
road_ports:
  - {force: Fr1, road: zr1}
  - {force: Fr2, road: zr2}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
