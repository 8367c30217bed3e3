"""Shared by the tests of the Python module (docs/python.md): paths and the vsim program.

ctest runs them with PYTHONPATH=build/python, VSIM_BIN (the vsim program of the same build)
and VSIM_SOURCE_DIR; run by hand from the source tree:
    PYTHONPATH=build/python VSIM_BIN=build/bin/vsim /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import pytest

SRC = pathlib.Path(os.environ.get("VSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
VSIM_BIN = os.environ.get("VSIM_BIN", str(SRC / "build" / "bin" / "vsim"))
QUARTER_CAR = str(SRC / "vehicles" / "models" / "quarter_car.urdf")
HALF_CAR = str(SRC / "vehicles" / "models" / "half_car.urdf")


def cli(*args, cwd=None):
    """Runs the vsim program; returns its standard output (fails the test on an error)."""
    p = subprocess.run([VSIM_BIN, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert p.returncode == 0, p.stderr
    return p.stdout


def read_csv(path):
    """A CSV vsim wrote: {column: [float, ...]}, with Python's exact float parsing."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    return {h: [float(r[i]) for r in rows] for i, h in enumerate(header)}


def read_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture
def src():
    return SRC
