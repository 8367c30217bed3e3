# Thesis Fig. 3.8(a) (Ch. 3.5, analysis.md §2.4): the trailing-arm six-port with outboard brakes,
# hard to the body loads and the braking torques, soft to the road. Torque ports pair T_i with
# the wheel's rotation relative to its arm (phi_i - phi_{i+3}), which carries the reaction.
name: trailing_arm_outboard
model: ../../vehicles/models/trailing_arm.urdf
hard: passivity_hard_outboard
soft: passivity_soft_outboard
load_ports:
  - {force: Fs, displacement: zs}
  - {force: Ts, displacement: phi3}
  - {force: T1, displacement: phi1_arm}
  - {force: T2, displacement: phi2_arm}
road_ports:
  - {force: Fr1, road: zr1}
  - {force: Fr2, road: zr2}
frequency: {from: 1.0e-2, to: 1.0e3, points: 100}
