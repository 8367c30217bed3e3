"""The half car linearised and passed to scipy.signal for a Bode plot (docs/python.md).

Run from the source tree after `make test`:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/bode_half_car.py
Writes half_car_bode.png in the current directory.
"""
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import scipy.signal

import vsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONTROLLER = ROOT / "controllers" / "thesis" / "half_car.yaml"

model = vsim.Model(ROOT / "vehicles" / "models" / "half_car.urdf")
passive = model.linearise(inputs=["zr1"], outputs=["zs_ddot"])
active = model.linearise(inputs=["zr1"], outputs=["zs_ddot"], controller=CONTROLLER)
print(passive)
print(active)

w = np.logspace(0, 3, 400)  # rad/s
fig, (ax_mag, ax_ph) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
for lin, label, style in ((passive, "passive", "-"), (active, "active (Ex. 6.1 controller)", "--")):
    _, mag, phase = scipy.signal.bode(lin.to_scipy(), w)
    ax_mag.semilogx(w / (2 * np.pi), mag, style, label=label)
    ax_ph.semilogx(w / (2 * np.pi), phase, style)
    k = np.argmax(mag)
    print(f"{label}: peak |zs_ddot/zr1| = {mag[k]:.2f} dB at {w[k] / (2 * np.pi):.2f} Hz")
ax_mag.set_ylabel("|zs_ddot / zr1| [dB re 1 (m/s^2)/m]")
ax_ph.set_ylabel("phase [deg]")
ax_ph.set_xlabel("frequency [Hz]")
ax_mag.legend()
ax_mag.set_title("Half car: front road input to body acceleration")
fig.tight_layout()
fig.savefig("half_car_bode.png", dpi=80)
print("written: half_car_bode.png")
