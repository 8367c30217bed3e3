"""A Python controller in the loop (vsim.SampledController) against the C sampled_pi plug-in."""
import os

import numpy as np
import pytest

import vsim
from conftest import QUARTER_CAR, SRC

PLUGIN_CTRL = str(SRC / "examples" / "plugins" / "sampled_pi" / "quarter_car_levelling.yaml")

# scenarios/files/quarter_car_plugin_sampled.yaml, shortened, without its compare: twin.
SCENARIO = {
    "name": "levelling",
    "model": QUARTER_CAR,
    "duration": 1.0,
    "inputs": {"Fs": {"step": {"time": 0.1, "value": -1000}}},
    "output": {"dt": 0.0005, "signals": ["zs", "D", "u", "Fs"]},
    "solver": {"rtol": 1e-10, "atol": 1e-12},
}


def pi_controller(kp=0.2, ki=5.0, u_max=0.15, rate=500.0):
    """examples/plugins/sampled_pi/sampled_pi.c in Python: e = -D, conditional integration."""
    T = 1.0 / rate
    state = {"integral": 0.0, "calls": []}

    def step(t, y):
        state["calls"].append(t)
        e = 0.0 - y[0]
        integral = state["integral"] + T * e
        u = kp * e + ki * integral
        if u > u_max:
            u = u_max
        elif u < -u_max:
            u = -u_max
        else:
            state["integral"] = integral
        return [u]

    return vsim.SampledController(step, rate=rate, inputs=["D"], outputs=["u"]), state


def test_python_pi_matches_the_c_plugin():
    c_run = vsim.run(dict(SCENARIO, controller=PLUGIN_CTRL))
    ctrl, state = pi_controller()
    py_run = vsim.run(SCENARIO, controller=ctrl)
    assert c_run.summary["controller"] == "quarter_car_levelling"
    assert py_run.summary["controller"] == "python"
    for name in ("zs", "D", "u"):
        assert np.allclose(py_run[name], c_run[name], rtol=0, atol=1e-9), name
    assert np.max(np.abs(c_run["u"])) > 0.01  # the controller did something
    # One call per sample instant t_k = k / 500, from t = 0 to the end.
    calls = np.array(state["calls"])
    assert calls[0] == 0.0 and len(calls) == 501
    assert np.allclose(calls, np.arange(501) / 500.0, rtol=0, atol=1e-12)
    # The zero-order hold: u is constant between samples (0.5 ms rows, 2 ms samples).
    u, t = py_run["u"], py_run.time
    k = (t > 0.2) & (t < 0.3)
    held = np.floor(t[k] * 500 + 1e-9)
    for h in np.unique(held):
        assert np.ptp(u[k][held == h]) == 0.0


def test_exception_in_step_stops_the_run_and_leaves_no_files(tmp_path):
    class Boom(Exception):
        pass

    calls = []

    def step(t, y):
        calls.append(t)
        if t > 0.055:
            raise Boom(f"no command at t = {t}")
        return np.zeros(1)

    out = tmp_path / "run"
    ctrl = vsim.SampledController(step, rate=100, inputs=["D"], outputs=["u"])
    with pytest.raises(Boom, match="no command"):
        vsim.run(SCENARIO, controller=ctrl, out=out)
    assert len(calls) == 7  # 0, 0.01, ..., 0.06: stopped at the first failure
    assert not out.exists()
    # Earlier outputs in the directory are put back as they were.
    vsim.run(dict(SCENARIO, duration=0.1), out=out)
    before = {f: (out / f).read_bytes() for f in os.listdir(out)}
    with pytest.raises(Boom):
        vsim.run(SCENARIO, controller=ctrl, out=out)
    assert {f: (out / f).read_bytes() for f in os.listdir(out)} == before


def test_bad_controller_arguments():
    with pytest.raises(ValueError, match="nope"):
        vsim.run(SCENARIO, controller=vsim.SampledController(
            lambda t, y: [0.0], rate=100, inputs=["nope"], outputs=["u"]))
    with pytest.raises(ValueError, match="returned"):
        vsim.run(SCENARIO, controller=vsim.SampledController(
            lambda t, y: [0.0, 1.0], rate=100, inputs=["D"], outputs=["u"]))
    with pytest.raises(ValueError, match="rate"):
        vsim.SampledController(lambda t, y: [0.0], rate=0, inputs=["D"], outputs=["u"])
    with pytest.raises(ValueError, match="callable"):
        vsim.SampledController(3, rate=10, inputs=["D"], outputs=["u"])
