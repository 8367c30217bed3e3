# Nonlinear full car (thesis App. E.1, M6), squat and dive under acceleration and braking,
# passive (thesis Fig. 7.7 solid lines; spec scenarios.md section 7). Magic Formula tyres
# (mf1987) with vertical springs and preloads, gravity, starting in the static equilibrium
# at the nominal configuration.
#   accetor: (0,0), (1,1), (6,1), (6,0): drive1 = drive2 = Taccel accetor(t), Taccel = 1000 N m;
#   braking: (0,0), (8,0), (9,-1), held: brake_i = 0.2 Tbrake_i |braking(t)|, Tbrake = 4200 N m
#   front, 2800 N m rear, i.e. 840 N m per front and 560 N m per rear wheel (60:40). The brakes
#   oppose the spin and fade to zero at rest (the thesis's TB and dz gates are not needed),
#   so the car stops and stays stopped.
# Initial forward speed 1.5e-3 m/s, wheel spins 5e-3 rad/s (rolling at r = 0.3 m), 15 s.
# Signs (FLAG S-e): ztheta > 0 is nose down (ISO pitch), zs is the CG height change, up
# positive (the thesis's E.1 outputs are down positive).
name: full_car_fig7_7
description: Nonlinear full car (E.1), acceleration then braking to rest, passive (Fig. 7.7)
model: ../../vehicles/models/full_car_nonlinear.urdf
duration: 15
initial:
  velocities: {x: 1.5e-3, spin1: 5.0e-3, spin2: 5.0e-3, spin3: 5.0e-3, spin4: 5.0e-3}
inputs:
  drive1: {table: [[0, 0], [1, 1000], [6, 1000], [6, 0]]}
  drive2: {table: [[0, 0], [1, 1000], [6, 1000], [6, 0]]}
  brake1: {table: [[8, 0], [9, 840]]}
  brake2: {table: [[8, 0], [9, 840]]}
  brake3: {table: [[8, 0], [9, 560]]}
  brake4: {table: [[8, 0], [9, 560]]}
# Events (docs/file-formats.md#events): the brakes are released when the car comes to rest
# (v_forward falls through 0 once braking has begun), so it stays stopped and does not roll back.
when:
  - {signal: v_forward, below: 0, after: 8, stop: [brake1, brake2, brake3, brake4]}
output:
  dt: 0.01
  signals: [v_forward, x, T1, T3, ztheta, zs, zphi, D1, D3, Fx1, Fx3, Fz1, Fz3, slip1, slip3, spin1, spin3, x_ddot]
