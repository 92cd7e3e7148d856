"""Shared by the rotavg module's tests: the built CLI, the bundled data sets,
and the JSON comparison that leaves out what differs by run (timings) or by
name (input.path)."""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("ROTAVG_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DATASETS = SOURCE / "resources" / "datasets"
EXE = os.environ.get("ROTAVG_EXE", str(SOURCE / "build" / "app" / "rotavg"))


def cli_json(*args):
    """json.loads of `rotavg average ARGS --json`."""
    out = subprocess.run([EXE, "average", *map(str, args), "--json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def comparable(doc, drop_input=("path",)):
    """The document without time_ms and the named input fields."""
    doc = json.loads(json.dumps(doc))
    for key in drop_input:
        doc["input"].pop(key)
    for m in doc["methods"]:
        m.pop("time_ms")
    return doc


@pytest.fixture
def datasets():
    return sorted(p for p in DATASETS.iterdir() if p.suffix in (".csv", ".c3d", ".trc"))
