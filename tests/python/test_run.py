"""vsim.run against `vsim run`: the same rows, the same numbers, the same summary."""
import json
import os

import numpy as np
import pytest

import vsim
from conftest import QUARTER_CAR, SRC, cli, read_csv, read_json

# The quarter car load step (scenarios/files/quarter_car_load_step.yaml), shortened.
SCENARIO = {
    "name": "qc_step",
    "model": QUARTER_CAR,
    "duration": 0.6,
    "inputs": {"Fs": {"step": {"time": 0.1, "value": 1000}}},
    "output": {"dt": 0.002, "signals": ["zs", "zu", "D", "Fr", "zs_ddot", "Fs"]},
    "solver": {"rtol": 1e-10, "atol": 1e-12},
}

VOLATILE = {"wall_time_s", "real_time_factor", "scenario_file"}


def test_dict_scenario_equals_cli(tmp_path):
    # JSON is YAML: the same scenario as a file for the CLI.
    f = tmp_path / "qc_step.yaml"
    f.write_text(json.dumps(SCENARIO))
    cli("run", f, "--set", "ks=20000", "--out", tmp_path / "cli")
    r = vsim.run(SCENARIO, set={"ks": 20000})
    ts = read_csv(tmp_path / "cli" / "timeseries.csv")
    assert list(r.signals) == [c for c in ts if c != "time"]
    assert np.array_equal(r.time, ts["time"])
    for name in r.signals:
        assert np.array_equal(r[name], ts[name]), name  # exactly: shortest round-trip CSV
    states = read_csv(tmp_path / "cli" / "states.csv")
    for name in r.states:
        assert np.array_equal(r.states[name], states[name]), name
    summary = read_json(tmp_path / "cli" / "summary.json")
    for key in summary:
        if key not in VOLATILE:
            assert r.summary[key] == summary[key], key
    assert r.summary["parameters"]["ks"] == 20000
    assert r.units["zs_ddot"] == "m/s^2"
    assert r.out is None


def test_file_scenario_with_compare_equals_cli(tmp_path):
    # A scenario file with a compare: twin (passive beside the sampled PI plug-in).
    path = SRC / "scenarios" / "files" / "quarter_car_plugin_sampled.yaml"
    text = path.read_text().replace("duration: 3.0", "duration: 0.4")
    f = tmp_path / "sampled.yaml"
    f.write_text(text.split("plots:")[0].replace("../../", str(SRC) + "/"))
    cli("run", f, "--out", tmp_path / "cli")
    r = vsim.run(f)
    assert r.label == "levelling" and r.compare.label == "passive"
    for run, d in ((r, tmp_path / "cli"), (r.compare, tmp_path / "cli" / "passive")):
        ts = read_csv(d / "timeseries.csv")
        assert np.array_equal(run.time, ts["time"])
        for name in run.signals:
            assert np.array_equal(run[name], ts[name]), name
    assert not np.array_equal(r["D"], r.compare["D"])  # the controller acts


def test_nothing_written_without_out(tmp_path, monkeypatch):
    # A temporary folder of this test's own: other tests running vsim.run at the same time
    # create (and remove) theirs in the shared TMPDIR.
    cwd, tmp = tmp_path / "cwd", tmp_path / "tmp"
    cwd.mkdir()
    tmp.mkdir()
    monkeypatch.chdir(cwd)
    monkeypatch.setenv("TMPDIR", str(tmp))
    r = vsim.run(SCENARIO)
    assert os.listdir(cwd) == []  # no runs/qc_step
    assert os.listdir(tmp) == []  # the run's temporary folder is gone
    assert len(r.time) == 301


def test_out_writes_the_cli_files(tmp_path):
    r = vsim.run(SCENARIO, out=tmp_path / "run")
    assert sorted(os.listdir(tmp_path / "run")) == ["states.csv", "summary.json", "timeseries.csv"]
    assert r.out == str(tmp_path / "run")
    ts = read_csv(tmp_path / "run" / "timeseries.csv")
    assert np.array_equal(r["zs"], ts["zs"])


def test_signals_summary_and_pandas():
    r = vsim.run(SCENARIO, params=None)
    assert r["time"] is r.time or np.array_equal(r["time"], r.time)
    assert isinstance(r.signals["zs"], np.ndarray) and r.signals["zs"].shape == r.time.shape
    s = r.summary["signals"]["zs"]
    assert s["max"] == r["zs"].max() and s["final"] == r["zs"][-1]
    assert s["rms"] == pytest.approx(np.sqrt(np.mean(r["zs"] ** 2)), rel=1e-12)
    assert "zs" in r and "nope" not in r
    with pytest.raises(KeyError, match="nope"):
        r["nope"]
    pd = pytest.importorskip("pandas")
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == list(r.signals)
    assert df.index.name == "time" and np.array_equal(df["zs"].to_numpy(), r["zs"])
