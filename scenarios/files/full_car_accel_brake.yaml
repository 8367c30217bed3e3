# The default scenario of `make run`: the nonlinear full car (thesis App. E.1, M6) driven from
# rest and braked to a stop (thesis Fig. 7.7), PASSIVE (solid lines, left video panel) beside
# ACTIVE (dashed, right): the Ch. 7 controller controllers/thesis/full_car.yaml
# (f5 f4 diag(Kc, Kc, Kwarp, Kc) f3 f2 f1) driving the Sharp actuators u1..u4, as the thesis ran
# it in E.1 (controllers.md section 7). full_car_fig7_7.yaml is the passive run alone and
# full_car_fig7_7_active.yaml the active one with its passive twin.
#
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
name: full_car_accel_brake
description: Nonlinear full car (E.1), drive then brake to rest - passive vs active (Fig. 7.7)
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
  signals: [v_forward, x, T1, T3, ztheta, zs, zphi, D1, D2, D3, D4, u1, u2, u3, u4, Fx1, Fx3, Fz1, Fz3, slip1, slip3, spin1, spin3, x_ddot]
allow_other_model: true
label: passive
compare: {label: active, controller: ../../controllers/thesis/full_car.yaml}
plots:
  - {file: pitch_heave.png, signals: [ztheta, zs], title: "Full car (E.1), drive then brake: pitch and heave, passive vs active"}
  - {file: speed.png, signals: [v_forward, x_ddot], title: "Forward speed and acceleration"}
  - {file: actuators.png, signals: [u1, u3], title: "Actuator commands (front right, rear right)"}
# Motion exaggerated 5 times about the nominal pose (shown on every frame); the camera follows
# the car, which travels about 100 m.
render: {camera: follow, fps: 25, size: 1280x480, exaggerate: 5, signals: [ztheta, zs, v_forward]}
