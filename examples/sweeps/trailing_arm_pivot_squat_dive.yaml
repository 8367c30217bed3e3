# Squat and dive against the arm pivot heights: the trailing-arm half car with rigid wheels
# (thesis Ch. 3, trailing_arm_rigid.urdf), front pivot height A_z x rear pivot height B_z
# (above Q, the body reference point; the wheel centres are at -0.35 m), driven from rest with
# drive torques of 1500 and 750 N m (reactions on the body) for 1.5 s, then from 2 s braked
# outboard with 1147 and 1687 N m (the torques of thesis Fig. 3.7), to 3 s.
#   squat: phi3.max, the largest nose-up pitch of the run (phi3 > 0 is nose up in this model),
#          with phi3.t_max saying when: up to 1.51 s it is the squat of driving; later, braking
#          pitches the nose up further (outboard brakes on these arms: anti-dive beyond 100 %);
#   dive:  phi3.final, the pitch at 3 s, one second into the braking (phi3 < 0 would be nose
#          down; with outboard brakes on these arms every geometry of the grid pitches nose up).
# Run with: vsim sweep examples/sweeps/trailing_arm_pivot_squat_dive.yaml   (docs/sweeps.md)
name: trailing_arm_pivot_squat_dive
description: trailing arm (rigid wheels), front x rear pivot heights against squat and dive
scenario: trailing_arm_drive_brake.yaml
parameters:
  A_z: {range: {from: -0.30, to: 0.00, steps: 7}}
  B_z: {range: {from: -0.30, to: 0.00, steps: 7}}
combine: grid
metrics: [phi3.max, phi3.t_max, phi3.final, zs.min, zs.max]
plots:
  - file: squat_vs_front_pivot.png
    title: "Trailing arm: largest nose-up pitch (squat) against the front pivot height, one line per rear pivot height"
    x: A_z
    y: phi3.max
    lines: B_z
  - file: dive_vs_front_pivot.png
    title: "Trailing arm: pitch 1 s into braking (dive) against the front pivot height, one line per rear pivot height"
    x: A_z
    y: phi3.final
    lines: B_z
  - kind: carpet
    file: dive_carpet.png
    title: "Trailing arm: pitch 1 s into braking over the front and rear pivot heights"
    x: A_z
    lines: B_z
    y: phi3.final
