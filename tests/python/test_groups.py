"""average(..., groups=...) is `rotavg average --group-by ... --json` (the
core's request::analyse_groups) on the drill table (tests/groups/tables, a
copy of the shared tables folder: 720 rows, 106 with NA quaternions, 144
groups Subject x Joint x Position): from the file the whole document, from
arrays with keys every group's results, bit for bit."""

import json

import numpy as np
import pytest

import rotavg
from conftest import EXE, SOURCE

DRILL = SOURCE / "tests" / "groups" / "tables" / "drill.csv"
READ = dict(format="quat-wxyz", columns="Q1,Q2,Q3,Q4", drop_missing=True)
CLI_READ = ["--format", "quat-wxyz", "--columns", "Q1,Q2,Q3,Q4", "--drop-missing"]


def cli_groups(*args):
    import subprocess

    out = subprocess.run([EXE, "average", str(DRILL), *map(str, args), "--json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def untimed(doc):
    doc = json.loads(json.dumps(doc))
    for g in doc["groups"]:
        for m in g["methods"]:
            m.pop("time_ms")
    return doc


def drill_arrays():
    """The table as arrays, its NA rows left out: q (N, 4), keys {column: (N,)}."""
    with open(DRILL) as f:
        head = [c.strip('"') for c in f.readline().strip().split(",")]
        rows = [line.strip().split(",") for line in f if line.strip()]
    rows = [r for r in rows if "NA" not in r]
    cols = {name: [r[k] for r in rows] for k, name in enumerate(head)}
    q = np.array([[float(cols[c][i]) for c in ("Q1", "Q2", "Q3", "Q4")]
                  for i in range(len(rows))])
    return q, {k: np.array([int(v) for v in cols[k]]) for k in ("Subject", "Joint", "Position")}


@pytest.mark.parametrize("groups", ["Subject,Joint,Position", ["Subject", "Joint", "Position"],
                                    [1, 2, 3]])
def test_a_grouped_file_is_the_clis_document(groups):
    got = rotavg.average(DRILL, groups=groups, methods="ri-rv,eu-svd,ri-trim", **READ)
    want = cli_groups("--group-by", "Subject,Joint,Position", "--methods", "ri-rv,eu-svd,ri-trim",
                      *CLI_READ)
    assert len(got) == 144 == want["input"]["groups"]
    assert untimed(got.to_dict()) == untimed(want)
    assert got.key_columns == ["Subject", "Joint", "Position"] or groups == [1, 2, 3]
    assert got.input["dropped"] == {"missing": 106, "invalid": 0}


def test_options_and_a_selection_that_fails_in_some_groups():
    got = rotavg.average(DRILL, groups="Subject,Joint", methods="ri-rv,ri-l1", confidence=0.9,
                         rows="0:20", **READ)
    want = cli_groups("--group-by", "Subject,Joint", "--methods", "ri-rv,ri-l1", "--confidence",
                      "0.9", "--rows", "0:20", *CLI_READ)
    assert untimed(got.to_dict()) == untimed(want)
    statuses = {m["status"] for g in want["groups"] for m in g["methods"]}
    assert "failed" in statuses and "ok" in statuses  # groups with fewer than 20 rows fail


def test_arrays_with_key_columns_give_the_clis_groups():
    q, keys = drill_arrays()
    assert len(q) == 720 - 106
    got = rotavg.average(q, groups=keys, methods="ri-rv,eu-svd,qaa")
    want = cli_groups("--group-by", "Subject,Joint,Position", "--methods", "ri-rv,eu-svd,qaa",
                      *CLI_READ)
    assert got.input["format"] == "array quat-wxyz"
    assert got.key_columns == ["Subject", "Joint", "Position"]
    # The 14 groups whose every row is NA are the file's only: no sample has their key.
    seen = [g for g in untimed(want)["groups"] if g["input"]["count"] > 0]
    assert len(got) == len(seen) == 130
    for g, w in zip(untimed(got.to_dict())["groups"], seen):
        assert g["key"] == w["key"]
        assert g["methods"] == w["methods"], g["key"]
        assert g["dispersion"] == w["dispersion"] and g["outliers"] == w["outliers"]
        assert g["input"]["count"] == w["input"]["count"]
    one = got.group(2, 1, 3)
    assert one.key == {"Subject": "2", "Joint": "1", "Position": "3"}
    assert one["ri-rv"].status == "ok" and one["ri-rv"].quat_wxyz.shape == (4,)


def test_keys_as_one_column_a_2d_array_or_columns():
    q, keys = drill_arrays()
    joined = np.array(["%d/%d/%d" % t for t in zip(*keys.values())])
    by_text = rotavg.average(q, groups=joined, methods="ri-rv")
    by_array = rotavg.average(q, groups=np.stack(list(keys.values()), axis=1), methods="ri-rv")
    by_list = rotavg.average(q, groups=list(keys.values()), methods="ri-rv")
    by_row = rotavg.average(q, groups=list(zip(*keys.values())), methods="ri-rv")
    assert [g.key for g in by_row] == [g.key for g in by_list]
    assert by_text.key_columns == ["group"]
    assert by_array.key_columns == by_list.key_columns == ["group1", "group2", "group3"]
    assert len(by_text) == len(by_array) == len(by_list) == 130
    for a, b, c in zip(by_text, by_array, by_list):
        assert a["ri-rv"].quat_wxyz.tolist() == b["ri-rv"].quat_wxyz.tolist()
        assert list(b.key.values()) == list(c.key.values())
        assert a.key["group"] == "/".join(b.key[k] for k in ("group1", "group2", "group3"))


def test_weights_with_groups_and_bad_keys():
    q, keys = drill_arrays()
    w = np.linspace(0.5, 2.0, len(q))
    got = rotavg.average(q, weights=w, groups=keys["Subject"], methods="ri-rv")
    assert len(got) == len(set(keys["Subject"].tolist()))
    assert all(g.input["weighted"] for g in got)
    with pytest.raises(rotavg.InputError, match="keys for 614 rotations"):
        rotavg.average(q, groups=keys["Subject"][:-1])
    with pytest.raises(TypeError, match="groups="):
        rotavg.average(q, group_by="Subject")
