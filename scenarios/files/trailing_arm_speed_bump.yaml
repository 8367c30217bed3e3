# A model with a forward coordinate on a road (docs/ride.md): the trailing-arm half car rolling
# at 10 m/s (no drive torque) over a 5 cm cosine bump 5 m ahead of the front wheel. The road
# is sampled under each tyre's actual contact point, so no speed is given.
name: trailing_arm_speed_bump
description: Trailing-arm half car rolling at 10 m/s over a 5 cm bump (road under the contact points)
model: ../../vehicles/models/trailing_arm.urdf
duration: 2
initial: {velocities: {body.t1: 10}}
road:
  events:
    - bump: {at: 5, height: 0.05, length: 1.0, shape: cosine}
output: {dt: 0.001, signals: [x, v_forward, zs, phi3, D1, D2, Fr1, Fr2, zs_ddot, zr1, zr2]}
plots:
  - {file: bump.png, signals: [zr1, zr2, zs, phi3, zs_ddot], title: "Trailing arm over a bump at 10 m/s"}
  - {file: bump_psd.png, kind: psd, signals: [zs_ddot], segment: 1, title: "Trailing arm over a bump at 10 m/s: PSD of body acceleration (1 s Hann segments)"}
