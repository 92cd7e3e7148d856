"""SciPy interop: a Rotation in (duck-typed by as_quat(), scalar last), a
Rotation out (as_scipy()), and eu-svd against Rotation.mean(), which minimises
the same chordal (Frobenius) cost (Eq. 5)."""

import numpy as np
from scipy.spatial.transform import Rotation

import rotavg


def test_a_rotation_stack_in_is_its_quaternions_scalar_last():
    r = Rotation.random(200, random_state=4)
    from_rotation = rotavg.average(r).to_dict()
    from_quat = rotavg.average(r.as_quat(), format="quat-xyzw").to_dict()
    assert from_rotation["input"]["format"] == "array quat-xyzw"
    for a, b in zip(from_rotation["methods"], from_quat["methods"]):
        a.pop("time_ms"), b.pop("time_ms")
        assert a == b


def test_a_single_rotation_is_a_set_of_one():
    r = Rotation.from_rotvec([0.1, 0.2, 0.3])
    res = rotavg.average(r, methods="ri-rv")
    assert res.input["count"] == 1
    assert np.allclose(res["ri-rv"].rotvec, [0.1, 0.2, 0.3], atol=1e-12)


def test_as_scipy_gives_the_average_and_eu_svd_is_scipys_mean():
    rng = np.random.default_rng(5)
    base = Rotation.from_rotvec([0.4, -0.2, 0.9])
    r = base * Rotation.from_rotvec(rng.normal(scale=0.2, size=(500, 3)))
    res = rotavg.average(r, methods="eu-svd,ri-rv")
    mean = res["eu-svd"].as_scipy()
    assert isinstance(mean, Rotation)
    assert np.allclose(mean.as_matrix(), res["eu-svd"].matrix, atol=1e-14)
    assert (mean.inv() * r.mean()).magnitude() < 1e-9
    # ri-rv is another average: near, not equal.
    assert 1e-9 < (res["ri-rv"].as_scipy().inv() * mean).magnitude() < 0.05


def test_as_scipy_refuses_a_result_without_a_rotation():
    res = rotavg.average(Rotation.random(50, random_state=1), methods="hinge-axis")
    assert res["hinge-axis"].quat_wxyz is None
    try:
        res["hinge-axis"].as_scipy()
    except ValueError as e:
        assert "hinge-axis gave no rotation" in str(e)
    else:
        raise AssertionError("as_scipy() of an axis-only result did not raise")
