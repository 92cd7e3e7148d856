"""Results.to_dict() is `rotavg average --json` for the same input, bit for
bit (JSON numbers are written with 17 digits, so equal floats are equal
doubles), on every bundled data set: from the file, and from the array in
memory against the CLI reading the same array from a .npy."""

import numpy as np
import pytest

import rotavg
from conftest import DATASETS, cli_json, comparable


def test_every_bundled_set_from_its_file(datasets):
    assert len(datasets) >= 7
    for path in datasets:
        got = rotavg.average(path).to_dict()
        want = cli_json(path)
        assert got["input"]["path"] == str(path)
        assert comparable(got) == comparable(want), path.name


def test_options_reach_the_core_as_on_the_command_line():
    path = DATASETS / "case2.csv"
    got = rotavg.average(path, methods="ri-rv,ri-l1,ri-trim", confidence=0.9, rows="0:40",
                         outlier_level=0.05).to_dict()
    want = cli_json(path, "--methods", "ri-rv,ri-l1,ri-trim", "--confidence", "0.9",
                    "--rows", "0:40", "--outlier-level", "0.05")
    assert comparable(got) == comparable(want)
    assert got["input"]["selected"] == 40
    assert got["methods"][0]["confidence"]["level"] == 0.9


def test_bootstrap_regions_equal_the_cli():
    path = DATASETS / "case1.csv"
    got = rotavg.average(path, methods="ri-rv", confidence=0.95, bootstrap=200, seed=7)
    want = cli_json(path, "--methods", "ri-rv", "--confidence", "0.95", "--bootstrap", "200",
                    "--seed", "7")
    assert comparable(got.to_dict()) == comparable(want)
    assert got["ri-rv"].confidence["kind"] == "bootstrap"


@pytest.mark.parametrize("order", ["C", "F"])
def test_an_array_in_memory_is_read_as_the_same_npy(tmp_path, datasets, order):
    for path in datasets:
        q, w, _, _ = rotavg.read(path)
        q = np.asarray(q, order=order)
        npy = tmp_path / (path.stem + ".npy")
        np.save(npy, q)
        got = rotavg.average(q).to_dict()
        want = cli_json(npy, "--format", "quat-wxyz")
        assert got["input"]["format"] == "array quat-wxyz"
        assert want["input"]["format"] == "npy quat-wxyz"
        assert comparable(got, ("path", "format")) == comparable(want, ("path", "format"))


def test_weights_from_an_array_equal_the_files_weight_column(tmp_path):
    rng = np.random.default_rng(3)
    q, _, _, _ = rotavg.read(DATASETS / "case1.csv")
    w = rng.uniform(0.1, 2.0, len(q))
    csv = tmp_path / "weighted.csv"
    rows = ["w,x,y,z,weight"] + [",".join(repr(float(v)) for v in (*qi, wi))
                                 for qi, wi in zip(q, w)]
    csv.write_text("\n".join(rows) + "\n")
    got = rotavg.average(q, weights=w).to_dict()
    want = cli_json(csv)
    assert got["input"]["weighted"] and want["input"]["weighted"]
    assert comparable(got, ("path", "format", "weights_column")) == \
        comparable(want, ("path", "format", "weights_column"))
