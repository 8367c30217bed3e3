# Thesis Fig. 3.9 (analysis.md §2.4): Fs = Ts = 0 (ports removed); can a passive network be stiff
# to outboard braking torques and soft to the road? [T1, T2, Fr1, Fr2] = Y [s(phi1 - phi4),
# s(phi2 - phi5), s zr1, s zr2].
name: trailing_arm_braking
model: ../../vehicles/models/trailing_arm.urdf
hard: passivity_hard_outboard
soft: passivity_soft_outboard
load_ports:
  - {force: T1, displacement: phi1_arm}
  - {force: T2, displacement: phi2_arm}
road_ports:
  - {force: Fr1, road: zr1}
  - {force: Fr2, road: zr2}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
