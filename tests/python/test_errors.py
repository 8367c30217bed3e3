"""Errors are Python exceptions with the CLI's file:line messages."""
import numpy as np
import pytest

import vsim
from conftest import QUARTER_CAR, SRC

BASE = {"name": "e", "model": QUARTER_CAR, "duration": 0.2, "output": {"dt": 0.01}}


def test_hierarchy():
    for e in (vsim.ModelError, vsim.ScenarioError, vsim.SolverError, vsim.ControllerError):
        assert issubclass(e, vsim.Error) and issubclass(e, Exception)
    assert not issubclass(vsim.Error, (ValueError, KeyError))


def test_model_error(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="bad">\n  <link name="a"/>\n  <vsim:nonsense/>\n</robot>\n')
    with pytest.raises(vsim.ModelError, match="bad.urdf"):
        vsim.Model(bad)
    with pytest.raises(vsim.ModelError, match="unknown parameter 'nope'"):
        vsim.Model(QUARTER_CAR, set={"nope": 1})
    with pytest.raises(vsim.ModelError, match="unknown parameter set"):
        vsim.Model(QUARTER_CAR, params="nope")
    with pytest.raises(vsim.ModelError, match="no_such.tir"):
        vsim.Tyre(tmp_path / "no_such.tir")


def test_scenario_error(tmp_path):
    f = tmp_path / "s.yaml"
    f.write_text("name: s\nmodel: %s\nduration: 1\ninputs:\n  nope: {constant: 1}\n" % QUARTER_CAR)
    with pytest.raises(vsim.ScenarioError, match=r"s\.yaml:5: key 'inputs\.nope'"):
        vsim.run(f)
    with pytest.raises(vsim.ScenarioError, match="duration"):
        vsim.run(dict(BASE, duration=-1))


def test_solver_error(tmp_path):
    with pytest.raises(vsim.SolverError, match="at t = "):
        vsim.run(dict(BASE, inputs={"Fs": {"constant": 1000}}, solver={"max_steps": 3}),
                 out=tmp_path / "r")
    assert not (tmp_path / "r").exists()


def test_controller_error(tmp_path):
    bad = tmp_path / "c.yaml"
    bad.write_text("vsim_controller: 1\nname: c\ninputs: [zs]\noutputs: [u]\ncontroller: 7\n")
    with pytest.raises(vsim.ControllerError, match="c.yaml"):
        vsim.Model(QUARTER_CAR).linearise(controller=bad)
    with pytest.raises(vsim.ControllerError, match="c.yaml"):
        vsim.run(BASE, controller=bad)


def test_bad_arguments():
    m = vsim.Model(QUARTER_CAR)
    # Named by the keyword, not by the command line's --inputs option.
    with pytest.raises(ValueError, match=r"^inputs: model 'quarter_car' has no input 'nope'; "):
        m.linearise(inputs=["nope"])
    with pytest.raises(ValueError, match=r"^outputs: model 'quarter_car' has no output 'nope'; "):
        m.linearise(outputs=["zs", "nope"])
    with pytest.raises(ValueError, match="list of names"):
        m.linearise(inputs="Fs")
    with pytest.raises(ValueError, match="broadcast"):
        vsim.Tyre("mf1987").forces(np.ones(3), np.ones(4))
    with pytest.raises(ValueError, match="iso8608"):
        vsim.ride(QUARTER_CAR, road="iso8608:Z", speed=20)
    with pytest.raises(KeyError, match="nope"):
        vsim.run(BASE)["nope"]


def test_a_bad_set_value_is_named_by_its_keyword():
    # vsim.run's set= reached the model as if from the command line ("--set ms=-5").
    with pytest.raises(vsim.ModelError, match=r"value -5 \(from set\['ms'\]\) is below the minimum 0"):
        vsim.run(BASE, set={"ms": -5})
