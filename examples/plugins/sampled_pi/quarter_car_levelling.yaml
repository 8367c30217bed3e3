# Ride-height levelling of the quarter car by the sampled PI plug-in sampled_pi.so
# (examples/plugins/sampled_pi/sampled_pi.c) at 500 Hz, zero-order hold: the actuator
# extension u is driven so that the strut deflection D returns to zero under a load.
# e = 0 - D (a compressed strut, D < 0, asks for a longer actuator).
vsim_controller: 1
name: quarter_car_levelling
description: Sampled PI on the strut deflection, 500 Hz, zero-order hold
model: quarter_car
inputs: [D]
outputs: [u]
controller:
  plugin:
    library: sampled_pi.so
    parameters: {kp: 0.2, ki: 5, u_max: 0.15}
    rate: 500
