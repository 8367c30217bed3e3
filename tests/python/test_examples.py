"""The worked examples of docs/python.md run as written and print what the page shows."""
import os
import re
import subprocess
import sys

import pytest

from conftest import SRC

DOC = (SRC / "docs" / "python.md").read_text()


def quoted_output(name):
    m = re.search(r"\$ PYTHONPATH=build/python /usr/bin/python3 examples/python/" + name +
                  r"\.py\n(.*?)```", DOC, re.S)
    assert m, f"docs/python.md quotes no output of {name}.py"
    return m.group(1)


@pytest.mark.parametrize("name", ["bode_half_car", "passive_vs_active", "python_controller"])
def test_example_prints_what_the_doc_shows(tmp_path, name):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(SRC / "examples" / "python" / (name + ".py"))],
                       capture_output=True, text=True, cwd=tmp_path, env=env)
    assert p.returncode == 0, p.stderr
    assert p.stdout == quoted_output(name)
    for png in re.findall(r"written: (\S+\.png)", p.stdout):
        assert (tmp_path / png).stat().st_size > 10000, png
