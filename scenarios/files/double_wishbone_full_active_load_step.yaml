# Active twin of double_wishbone_full_load_step.yaml: the thesis controller controllers/thesis/double_wishbone_full.yaml in the
# loop; the compare run is the passive suspension (controller: none).
# Full-car double wishbone, passive: a 500 N m pitch moment step at 0.1 s and a 300 N m roll
# moment step at 1.0 s on the body.
name: double_wishbone_full_active_load_step
description: Double-wishbone full car, pitch and roll moment steps - active (double_wishbone_full) vs passive
model: ../../vehicles/models/double_wishbone_full.urdf
duration: 2.5
inputs:
  Ttheta: {step: {time: 0.1, value: 500}}
  Tphi: {step: {time: 1.0, value: 300}}
output:
  dt: 0.002
  signals: [zs, ztheta, zphi, zu1, zu2, zu3, zu4, D1, D2, D3, D4, zs_ddot, ztheta_ddot, zphi_ddot, u1, u2, u3, u4]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
controller: ../../controllers/thesis/double_wishbone_full.yaml
compare: {label: passive, controller: none}
