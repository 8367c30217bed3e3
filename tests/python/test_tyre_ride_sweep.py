"""vsim.Tyre, vsim.ride and vsim.sweep against `vsim tyre`, `vsim ride` and `vsim sweep`."""
import numpy as np
import pytest

import vsim
from conftest import HALF_CAR, QUARTER_CAR, SRC, cli, read_csv, read_json

TIR = str(SRC / "tyres" / "data" / "example_205_60R15.tir")


@pytest.mark.parametrize("tyre", ["mf1987", TIR])
def test_tyre_equals_cli(tyre):
    text = cli("tyre", tyre, "--fz", "2000,4000", "--slip", "-0.2:0.2:0.05",
               "--slip-angle", "0,0.05", "--camber", "0.02")
    lines = text.strip().splitlines()
    cols = lines[0].split(",")
    rows = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    c = {n: rows[:, i] for i, n in enumerate(cols)}
    f = vsim.Tyre(tyre).forces(c["fz"], c["slip"], c["slip_angle"], camber=0.02)
    for k in ("fx", "fy", "mz", "mx", "my"):
        # The CLI prints 10 significant digits.
        assert np.allclose(f[k], c[k], rtol=1e-9, atol=1e-9), k


def test_tyre_broadcasts():
    t = vsim.Tyre("mf1987")
    fz = np.array([2000.0, 3000.0, 4000.0])[:, None]
    slip = np.linspace(-0.3, 0.3, 7)[None, :]
    f = t.forces(fz, slip)
    assert f["fx"].shape == (3, 7)
    for i in range(3):
        for j in range(7):
            assert f["fx"][i, j] == t.forces(fz[i, 0], slip[0, j])["fx"]
    assert np.all(np.sign(f["fx"][:, 4:]) > 0) and np.allclose(f["fx"][:, 3], 0, atol=1e-9)
    assert t.forces(3000.0, 0.1)["fx"].shape == ()


def test_ride_equals_cli(tmp_path):
    cli("ride", HALF_CAR, "--road", "iso8608:C", "--speed", "20", "-o", tmp_path / "r.json")
    j = read_json(tmp_path / "r.json")
    r = vsim.ride(HALF_CAR, road="iso8608:C", speed=20)
    assert list(r["outputs"]) == list(j["outputs"])
    for name, e in j["outputs"].items():
        assert r["outputs"][name] == e, name  # exactly (nlohmann writes round-trip doubles)
    assert r["wheels"] == j["wheels"] and r["speed"] == 20


SWEEP = """name: qc_small
linearise:
  model: {model}
  inputs: [Fs]
  outputs: [zs, zu]
parameters:
  ks: {{values: [10000, 15000, 20000]}}
  cs: {{values: [1000, 2000]}}
combine: grid
"""


def test_sweep_equals_cli(tmp_path):
    f = tmp_path / "sweep.yaml"
    f.write_text(SWEEP.format(model=QUARTER_CAR))
    cli("sweep", f, "--out", tmp_path / "cli", "-j", "2")
    want = (tmp_path / "cli" / "results.csv").read_text().strip().splitlines()
    t = vsim.sweep(f, jobs=2)
    assert t.out is None and len(t) == 6
    assert t.columns == want[0].split(",")
    header = want[0].split(",")
    for i, line in enumerate(want[1:]):
        cells = line.split(",")
        for c, cell in zip(header, cells):
            v = t[c][i]
            if isinstance(v, str):
                assert v == cell, c
            elif cell:
                assert v == float(cell), c
    assert list(t["ks"]) == [10000, 10000, 15000, 15000, 20000, 20000]
    with pytest.raises(KeyError, match="nope"):
        t["nope"]
    pd = pytest.importorskip("pandas")
    assert list(t.to_pandas().columns) == t.columns
