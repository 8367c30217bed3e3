"""A Python controller in the loop: the sampled PI of examples/plugins/sampled_pi in Python,
run against the C plug-in (docs/python.md).

Run from the source tree after `make test`:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/python_controller.py
"""
import pathlib

import numpy as np

import vsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "files" / "quarter_car_plugin_sampled.yaml"


def sampled_pi(kp=0.2, ki=5.0, u_max=0.15, rate=500.0):
    """e = -D, I += T e, u = kp e + ki I, clipped (no integration while clipped)."""
    T = 1.0 / rate
    integral = 0.0

    def step(t, y):
        nonlocal integral
        e = -y[0]
        i = integral + T * e
        u = kp * e + ki * i
        if abs(u) > u_max:
            u = np.sign(u) * u_max
        else:
            integral = i
        return [u]

    return vsim.SampledController(step, rate=rate, inputs=["D"], outputs=["u"])


c_run = vsim.run(SCENARIO)  # the scenario's controller: the C plug-in sampled_pi.so
py_run = vsim.run(SCENARIO, controller=sampled_pi())
print(f"C plug-in : D at 3 s = {c_run['D'][-1]:+.3e} m, max |u| = {np.abs(c_run['u']).max():.5f} m")
print(f"Python    : D at 3 s = {py_run['D'][-1]:+.3e} m, max |u| = {np.abs(py_run['u']).max():.5f} m")
print(f"passive   : D at 3 s = {py_run.compare['D'][-1]:+.3e} m")
print(f"largest difference C - Python: D {np.abs(c_run['D'] - py_run['D']).max():.1e} m, "
      f"u {np.abs(c_run['u'] - py_run['u']).max():.1e} m")
