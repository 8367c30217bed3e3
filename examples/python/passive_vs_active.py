"""A passive against an active run, plotted with matplotlib (docs/python.md).

scenarios/files/half_car_active_load_step.yaml runs the thesis controller in the loop and its
passive twin (compare:). Run from the source tree after `make test`:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/passive_vs_active.py
Writes half_car_active.png in the current directory.
"""
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import vsim

ROOT = pathlib.Path(__file__).resolve().parents[2]

r = vsim.run(ROOT / "scenarios" / "files" / "half_car_active_load_step.yaml")
p = r.compare  # the passive twin
for run, label in ((p, "passive"), (r, "active")):
    print(f"{label:8s} peak zs {run.summary['signals']['zs']['max']:.5f} m, "
          f"peak |zpsi| {run.summary['signals']['zpsi']['peak_abs']:.6f} rad, "
          f"final zs {run['zs'][-1]:.5f} m")

fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
for name, ax in zip(("zs", "zpsi", "u1"), axes):
    ax.plot(p.time, p[name], "-", label="passive")
    ax.plot(r.time, r[name], "--", label="active")
    ax.set_ylabel(f"{name} [{r.units[name]}]")
axes[0].legend()
axes[-1].set_xlabel("time [s]")
axes[0].set_title("Half car: 500 N heave step at 0.1 s, 40 N m pitch step at 1 s")
fig.tight_layout()
fig.savefig("half_car_active.png", dpi=80)
print("written: half_car_active.png")
