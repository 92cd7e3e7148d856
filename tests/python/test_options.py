"""The keywords come from the request's option tables: every entry is a
keyword of average() with its help in the docstring and a typed parameter in
the stubs; values are checked by the tables' own rules."""

import os
from pathlib import Path

import numpy as np
import pytest

import rotavg

Q = np.array([[1.0, 0.0, 0.0, 0.0], [0.99875, 0.04998, 0.0, 0.0], [0.995, 0.0, 0.0998, 0.0]])
Q /= np.linalg.norm(Q, axis=1, keepdims=True)


def test_every_table_entry_is_documented_and_typed():
    entries = rotavg.options()
    keys = {o["key"] for o in entries}
    assert {"format", "degrees", "methods", "max_iterations", "confidence", "bootstrap", "seed",
            "rows", "orthonormalize"} <= keys
    stub = (Path(rotavg.__file__).parent / "__init__.pyi").read_text()
    for o in entries:
        assert o["help"] in rotavg.average.__doc__, o["key"]
        assert "    %s:" % o["key"] in stub, o["key"]
        if o["group"] == "read":
            assert o["help"] in rotavg.read.__doc__


@pytest.mark.parametrize("kwargs, error, text", [
    ({"confidence": 1.5}, ValueError, "confidence: the level must be between 0 and 1"),
    ({"methods": "eu-svd,nope"}, ValueError, "methods: unknown method"),
    ({"bootstrap": 10}, ValueError, "bootstrap needs confidence"),
    ({"format": "quat"}, ValueError, "format: unknown format 'quat'"),
    ({"seed": -1, "confidence": 0.9, "bootstrap": 5}, ValueError, "seed -1: must be a whole"),
    ({"colour": "red"}, TypeError, "unexpected keyword argument 'colour'"),
    ({"orthonormalize": 1}, TypeError, "orthonormalize takes True or False"),
    ({"max_iterations": [1]}, TypeError, "max_iterations takes INT (a str or a number), not list"),
    ({"label": "t"}, TypeError, "label names a column"),
])
def test_values_are_checked_by_the_tables(kwargs, error, text):
    with pytest.raises(error) as e:
        rotavg.average(Q, **kwargs)
    assert text in str(e.value)


def test_methods_as_a_list_and_the_results_in_their_order():
    r = rotavg.average(Q, methods=["ri-l1", "eu-svd"], max_iterations=50)
    assert list(r) == ["ri-l1", "eu-svd"]
    assert len(r) == 2 and "eu-svd" in r


def test_formats_and_degrees():
    rv = np.array([[10.0, 0.0, 0.0], [20.0, 0.0, 0.0]])
    r = rotavg.average(rv, format="rotvec", degrees=True, methods="ri-rv")["ri-rv"]
    assert r.angle_deg == pytest.approx(15.0, abs=1e-9)
    eul = rotavg.average(np.array([[0.0, 0.0, 30.0]]), format="euler-ZYX", degrees=True,
                         methods="eu-svd")["eu-svd"]
    assert eul.angle_deg == pytest.approx(30.0, abs=1e-9)
    m = rotavg.average(np.tile(np.eye(3), (3, 1, 1)), methods="eu-svd")
    assert m.input["format"] == "array matrix"
    assert np.allclose(m["eu-svd"].matrix, np.eye(3))


def test_strided_and_byte_swapped_arrays_give_the_same_results():
    big = np.zeros((3, 8))
    big[:, ::2] = Q
    view = big[:, ::2]
    assert not view.flags.c_contiguous
    swapped = Q.astype(">f8")
    want = rotavg.average(Q, methods="ri-rv")["ri-rv"].quat_wxyz
    assert (rotavg.average(view, methods="ri-rv")["ri-rv"].quat_wxyz == want).all()
    assert (rotavg.average(swapped, methods="ri-rv")["ri-rv"].quat_wxyz == want).all()


def test_read_returns_arrays():
    src = Path(os.environ.get("ROTAVG_SOURCE_DIR", Path(__file__).resolve().parents[2]))
    q, w, t, labels = rotavg.read(src / "resources" / "datasets" / "pendulum.csv")
    assert q.shape[1] == 4 and q.dtype == np.float64
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    assert t is not None and t.shape == (len(q),) and (np.diff(t) > 0).all()
    assert w is None or w.shape == (len(q),)
    q2, _, t2, _ = rotavg.read(src / "resources" / "datasets" / "pendulum.csv", time_column="none")
    assert t2 is None and (q2 == q).all()
