"""Bad input raises rotavg.InputError with the core's message (never a crash
of the interpreter): wrong shape, dtype, NaN, non-unit, empty, bad weights,
and a bad file with its FILE:LINE:COL."""

import numpy as np
import pytest

import rotavg


def error_of(*args, **kwargs):
    with pytest.raises(rotavg.InputError) as e:
        rotavg.average(*args, **kwargs)
    return e.value


def test_input_error_is_a_value_error_with_its_parts():
    e = error_of(np.array([[1.0, 0.0, np.nan, 0.0]]))
    assert isinstance(e, ValueError)
    assert str(e) == ("rotations: array rotation 0 (element [0, 2], byte offset 16): "
                      "non-finite value nan")
    assert (e.file, e.line, e.column) == ("rotations", 0, 0)
    assert e.message.startswith("array rotation 0")


@pytest.mark.parametrize("shape", [(10, 5), (10, 3, 4), (7,), (2, 2, 2, 2)])
def test_wrong_shapes(shape):
    e = error_of(np.ones(shape))
    assert "shape" in str(e)


@pytest.mark.parametrize("dtype", [np.int64, np.complex128, object, np.bool_])
def test_wrong_dtypes(dtype):
    e = error_of(np.ones((3, 4), dtype=dtype))
    assert "float64 or float32" in str(e)


def test_strings_are_not_rotations():
    assert "float64 or float32" in str(error_of([["a", "b", "c", "d"]]))


def test_nan_and_inf_name_the_element():
    q = np.tile([1.0, 0.0, 0.0, 0.0], (5, 1))
    q[3, 1] = np.inf
    assert "array rotation 3 (element [3, 1]" in str(error_of(q))


def test_non_unit_quaternions():
    e = error_of(np.array([[1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]]))
    assert "array rotation 1" in str(e) and "quaternion norm 2 is not 1" in str(e)


def test_non_orthonormal_matrices():
    m = np.tile(np.eye(3), (4, 1, 1))
    m[2, 0, 0] = 1.5
    assert "not orthonormal" in str(error_of(m))


@pytest.mark.parametrize("empty", [np.zeros((0, 4)), np.zeros((0, 3, 3)), []])
def test_empty(empty):
    assert "rotations:" in str(error_of(empty))


def test_float32_is_read():
    q = np.array([[1.0, 0.0, 0.0, 0.0], [0.8, 0.6, 0.0, 0.0]], dtype=np.float32)
    r = rotavg.average(q, methods="eu-svd")
    assert r.input["format"] == "array quat-wxyz" and r["eu-svd"].status == "ok"
    assert r["eu-svd"].angle == pytest.approx(np.arctan2(0.6, 0.8), abs=1e-6)


def test_bad_weights():
    q = np.tile([1.0, 0.0, 0.0, 0.0], (3, 1))
    assert "one value per rotation (3)" in str(error_of(q, weights=[1.0, 2.0]))
    assert "negative weight" in str(error_of(q, weights=[1.0, -2.0, 1.0]))
    assert "is zero" in str(error_of(q, weights=[0.0, 0.0, 0.0]))


def test_a_bad_file_gives_file_line_column(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("w,x,y,z\n1,0,0,0\n1,0,zero,0\n")
    with pytest.raises(rotavg.InputError) as e:
        rotavg.average(f)
    assert str(e.value).startswith(str(f) + ":3:")
    assert e.value.line == 3 and e.value.column > 0
    with pytest.raises(rotavg.InputError) as e:
        rotavg.read(f)
    assert e.value.line == 3


def test_a_missing_file():
    with pytest.raises(rotavg.InputError) as e:
        rotavg.read("/nonexistent/rotations.csv")
    assert "cannot open" in str(e.value)
