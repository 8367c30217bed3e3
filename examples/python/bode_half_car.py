"""The half car linearised and passed to scipy.signal for a Bode plot (docs/python.md).

Passive, and closed loop with the thesis's Ex. 6.1 controller (structure U2): the controller
changes the response to loads on the body (Fs -> zs) and leaves the response to the road
(zr1 -> zs_ddot) as it was, the point of U2 (thesis Ch. 6).

Run from the source tree after `make test`:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/bode_half_car.py
Writes half_car_bode.png in the current directory.
"""
import pathlib
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import scipy.signal

import vsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONTROLLER = ROOT / "controllers" / "thesis" / "half_car.yaml"

model = vsim.Model(ROOT / "vehicles" / "models" / "half_car.urdf")
w = np.logspace(-1, 2.5, 300)  # rad/s
fig, (ax_mag, ax_ph) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
road = {}
for controller, label, style in ((None, "passive", "-"), (CONTROLLER, "active (Ex. 6.1)", "--")):
    lin = model.linearise(inputs=["Fs", "zr1"], outputs=["zs", "zs_ddot"], controller=controller)
    print(lin)
    compliance = lin.to_scipy()  # a scipy.signal.StateSpace; Fs -> zs is its first channel
    siso = scipy.signal.StateSpace(compliance.A, compliance.B[:, :1], compliance.C[:1],
                                   compliance.D[:1, :1])
    with warnings.catch_warnings():  # scipy goes through a transfer function of high order
        warnings.simplefilter("ignore", scipy.signal.BadCoefficients)
        _, mag, phase = scipy.signal.bode(siso, w)
    g = lin.freqresp(w)  # vsim's own G(jw) = C (jwI - A)^-1 B + D
    assert np.allclose(mag, 20 * np.log10(np.abs(g[:, 0, 0])), atol=1e-6)
    road[label] = g[:, 1, 1]
    ax_mag.semilogx(w / (2 * np.pi), mag, style, label=label)
    ax_ph.semilogx(w / (2 * np.pi), phase, style)
    print(f"  {label}: static compliance zs/Fs = {abs(g[0, 0, 0]) * 1e6:.2f} um/N, "
          f"peak {mag.max():.2f} dB re 1 m/N at {w[np.argmax(mag)] / (2 * np.pi):.2f} Hz")
d = np.max(np.abs(road["passive"] - road["active (Ex. 6.1)"]) / np.abs(road["passive"]))
print(f"zr1 -> zs_ddot, active against passive: largest relative difference {d:.1e}")
ax_mag.set_ylabel("|zs / Fs| [dB re 1 m/N]")
ax_ph.set_ylabel("phase [deg]")
ax_ph.set_xlabel("frequency [Hz]")
ax_mag.legend()
ax_mag.set_title("Half car: heave load to body displacement")
fig.tight_layout()
fig.savefig("half_car_bode.png", dpi=80)
print("written: half_car_bode.png")
