# Half-car double wishbone (Ch. 8.1 / F.1, listing tyres 500e3 N/m), passive: a 1 cm road step
# under the right tyre (1) at 0.1 s. Excites heave and roll through the four-bar linkages.
name: double_wishbone_half_road_step
description: Double-wishbone half car, 1 cm road step under the right tyre
model: ../../vehicles/models/double_wishbone_half.urdf
duration: 3.0
inputs:
  zr1: {step: {time: 0.1, value: 0.01}}
output:
  dt: 0.002
  signals: [zs, zpsi, ys, zu1, zu2, D1, D2, Fr1, Fr2, zs_ddot, zpsi_ddot]
solver: {rtol: 1.0e-8, atol: 1.0e-10}
