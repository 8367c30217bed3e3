"""vsim.Model against `vsim info/linearise/modes/equilibrium`: the same matrices, bit for bit."""
import numpy as np
import pytest
import scipy.signal

import vsim
from conftest import HALF_CAR, QUARTER_CAR, SRC, cli, read_json

HALF_CAR_CTRL = str(SRC / "controllers" / "thesis" / "half_car.yaml")


@pytest.mark.parametrize("model, args, kwargs", [
    (QUARTER_CAR, ["--inputs", "zr,Fs", "--outputs", "zs,zs_ddot"],
     {"inputs": ["zr", "Fs"], "outputs": ["zs", "zs_ddot"]}),
    (HALF_CAR, ["--params", "soft"], {}),
    (HALF_CAR, ["--controller", HALF_CAR_CTRL], {"controller": HALF_CAR_CTRL}),
    (QUARTER_CAR, ["--at", "nominal", "--set", "ks=15000"], {"at": "nominal"}),
])
def test_linearise_equals_cli_json(tmp_path, model, args, kwargs):
    cli("linearise", model, *args, "-o", tmp_path / "l.json")
    j = read_json(tmp_path / "l.json")
    m = vsim.Model(model, params="soft" if "--params" in args else None,
                   set={"ks": 15000} if "--set" in args else {})
    lin = m.linearise(**kwargs)
    for k in "ABCD":
        want = np.array(j[k], dtype=float).reshape(getattr(lin, k).shape)
        assert np.array_equal(getattr(lin, k), want), k  # exactly
    assert lin.states == j["states"] and lin.inputs == j["inputs"]
    assert lin.outputs == j["outputs"]
    assert lin.operating_point == j["operating_point"]


def test_scipy_and_freqresp():
    lin = vsim.Model(QUARTER_CAR).linearise(inputs=["zr"], outputs=["zs", "zu"])
    ss = lin.to_scipy()
    assert isinstance(ss, scipy.signal.StateSpace)
    assert np.array_equal(ss.A, lin.A) and np.array_equal(ss.D, lin.D)
    w = np.logspace(-1, 3, 40)
    g = lin.freqresp(w)
    assert g.shape == (40, 2, 1) and g.dtype == complex
    # Independently: C (jw I - A)^-1 B + D, and scipy's own response.
    n = lin.A.shape[0]
    for k in (0, 17, 39):
        want = lin.C @ np.linalg.solve(1j * w[k] * np.eye(n) - lin.A, lin.B) + lin.D
        assert np.allclose(g[k], want, rtol=1e-10, atol=0)
    _, h = scipy.signal.freqresp(scipy.signal.StateSpace(lin.A, lin.B, lin.C[:1], lin.D[:1]), w)
    assert np.allclose(g[:, 0, 0], h, rtol=1e-9)
    # The d.c. gain of zs to zr is 1 (the car follows a raised road).
    assert abs(lin.freqresp([1e-6])[0, 0, 0] - 1) < 1e-6
    with pytest.raises(ValueError, match="1-D"):
        lin.freqresp(np.ones((2, 2)))


def test_modes_equal_cli_json():
    j = __import__("json").loads(cli("modes", HALF_CAR, "--format", "json"))
    modes = vsim.Model(HALF_CAR).modes()
    assert len(modes) == len(j)
    for m, c in zip(modes, j):
        assert m["eigenvalue"] == complex(c["eigenvalue_real"], c["eigenvalue_imag"])
        assert m["natural_frequency_rad_s"] == c["natural_frequency_rad_s"]
        assert m["damping_ratio"] == c["damping_ratio"]
        assert m["dominant_state"] == c["dominant_state"]


def test_equilibrium_equals_cli(tmp_path):
    model = str(SRC / "vehicles" / "models" / "double_wishbone_half.urdf")
    cli("equilibrium", model, "--input-value", "Fs=-200", "-o", tmp_path / "eq.yaml")
    want = {}
    for line in (tmp_path / "eq.yaml").read_text().splitlines():
        if line.startswith("  "):
            k, v = line.strip().split(": ")
            want[k] = float(v)  # %.17g: the same double
    eq = vsim.Model(model).equilibrium(inputs={"Fs": -200})
    for k, v in eq["positions"].items():
        assert v == want[k], k
    assert eq["inputs"]["Fs"] == -200
    assert eq["acceleration_residual"] < 1e-8


def test_info():
    info = vsim.Model(HALF_CAR, params="soft").info
    assert info["name"] == "half_car" and info["parameter_set"] == "soft"
    assert info["dof"] == len(info["coordinates"])
    assert "soft" in info["sets"]
    text = cli("info", HALF_CAR, "--params", "soft")
    for name in list(info["inputs"]) + list(info["outputs"]) + list(info["parameters"]):
        assert name in text
    for b in info["bodies"]:
        assert b["name"] in text
