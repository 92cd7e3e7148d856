"""No leak over 10^4 calls: Python objects (tracemalloc), the input's
reference count, and the process's resident memory (the C++ side)."""

import gc
import sys
import tracemalloc

import numpy as np
import pytest

import rotavg

CALLS = 10_000


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4


def calls(q, count):
    for _ in range(count):
        r = rotavg.average(q, methods="eu-svd,ri-rv", confidence=0.9)
        r.to_dict()
        r["ri-rv"].as_scipy()


def test_no_leak_over_ten_thousand_calls():
    q = np.array([[1.0, 0.0, 0.0, 0.0], [0.99875, 0.04998, 0.0, 0.0], [0.995, 0.0, 0.0998, 0.0]])
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    calls(q, 100)  # warm: SciPy's import, caches, the allocator's pools
    gc.collect()
    refs = sys.getrefcount(q)
    rss = resident_kib()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    calls(q, CALLS)
    gc.collect()
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert grown < 64 * 1024, grown
    assert sys.getrefcount(q) == refs
    assert resident_kib() - rss < 4 * 1024


def test_no_leak_on_errors():
    bad = np.array([[1.0, 0.0, np.nan, 0.0]])
    for _ in range(100):
        with pytest.raises(rotavg.InputError):
            rotavg.average(bad)
    gc.collect()
    refs = sys.getrefcount(bad)
    rss = resident_kib()
    for _ in range(CALLS):
        try:
            rotavg.average(bad)
        except rotavg.InputError:
            pass
    gc.collect()
    assert sys.getrefcount(bad) == refs
    assert resident_kib() - rss < 4 * 1024


def test_no_leak_with_groups():
    rng = np.random.default_rng(5)
    q = rng.normal(size=(40, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    keys = np.arange(40) % 4
    for _ in range(50):
        rotavg.average(q, groups=keys, methods="ri-rv").to_dict()
    gc.collect()
    refs = (sys.getrefcount(q), sys.getrefcount(keys))
    rss = resident_kib()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for _ in range(CALLS // 10):
        g = rotavg.average(q, groups=keys, methods="ri-rv")
        g.to_dict()
        g.group(3)["ri-rv"].quat_wxyz
    del g  # the last result (its document, about 80 KiB) is no leak
    gc.collect()
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert grown < 64 * 1024, grown
    assert (sys.getrefcount(q), sys.getrefcount(keys)) == refs
    assert resident_kib() - rss < 4 * 1024
