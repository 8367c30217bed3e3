# Sky-hook damping on the quarter car through the example plug-in skyhook.so
# (examples/plugins/skyhook/skyhook.c): u = -(c_sky / ks) * zs_dot, the velocity filtered by
# 1 / (tau s + 1). The actuator sits in series with the strut spring ks, so ks * u is the
# sky-hook force -c_sky * zs_dot up to the actuator's bandwidth.
vsim_controller: 1
name: quarter_car_skyhook
description: Sky-hook damper (c_sky = 3000 N s/m) as a C plug-in with one filter state
model: quarter_car
parameters:
  c_sky: 3000
inputs: [zs_dot]
outputs: [u]
controller:
  plugin:
    library: skyhook.so     # a bare name: VSIM_PLUGIN_PATH, this folder, then vsim's plug-in folder
    parameters: {c_sky: "${c_sky}", k: "${ks}", tau: 0.01}
