"""The README's "From Python" examples run as written: each ```python block of
the section, as a script of its own with Debian's interpreter, in a scratch
folder that sees the bundled data sets at resources/datasets."""

import os
import re
import subprocess
import sys

from conftest import SOURCE


def examples():
    text = (SOURCE / "README.md").read_text()
    section = text.split("\n## From Python\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)


def run(code, tmp_path):
    (tmp_path / "resources").symlink_to(SOURCE / "resources")
    script = tmp_path / "example.py"
    script.write_text(code)
    env = dict(os.environ)
    return subprocess.run([os.environ.get("ROTAVG_PYTHON", sys.executable), str(script)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)


def test_the_section_has_its_two_examples():
    assert len(examples()) == 2


def test_the_notebook_example(tmp_path):
    out = run(examples()[0], tmp_path)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert [line.split()[:2] for line in lines[:3]] == [["ri-rv", "ok"], ["eu-svd", "ok"],
                                                       ["ri-l1", "ok"]]
    assert "kind: asymptotic" in out.stdout
    assert "mean as ZYX Euler angles" in out.stdout


def test_the_multiprocessing_example(tmp_path):
    out = run(examples()[1], tmp_path)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert len(lines) >= 5
    assert all(re.match(r"second \d+: ok \[", line) for line in lines), out.stdout
