#!/usr/bin/python3
"""rotavg.average from Python against the same work in C++ and against SciPy.

Usage: tools/bench-python.py [BUILD_DIR]   (default build/; Debian's python3)
On one (10^6, 4) float64 array of unit quaternions (w, x, y, z): the best of
several runs of rotavg.average(q, methods=M) against the C++ program
BUILD_DIR/tests/bench/bench_memory_average (the same array read from memory by
io::read_memory_rotations and averaged by analyse(), in process), and against
SciPy: Rotation.from_quat(q).mean() (the chordal L2 mean, as eu-svd) and a
Karcher loop (the Riemannian mean, as ri-m/ri-rv); then the call overhead of
rotavg.average on a 3-row array.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation

build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
sys.path.insert(0, os.path.join(build, "python"))
import rotavg  # noqa: E402
from scipy_reference import best_time, karcher  # noqa: E402

N = 10**6


def main():
    rng = np.random.default_rng(1)
    base = Rotation.from_rotvec([0.3, -0.5, 0.8])
    rots = base * Rotation.from_rotvec(rng.normal(scale=0.3, size=(N, 3)))
    xyzw = rots.as_quat()
    q = np.ascontiguousarray(xyzw[:, [3, 0, 1, 2]])  # w, x, y, z
    exe = os.path.join(build, "tests", "bench", "bench_memory_average")
    print("N = %d, %d threads (OpenMP default)" % (N, os.cpu_count()))
    print("%-8s %10s %10s %7s %10s %22s %9s" % ("method", "Python ms", "C++ ms", "ratio",
                                                 "C++ read", "SciPy ms", "speed-up"))
    karcher_ms = None
    goals = []
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "q.f64")
        q.tofile(raw)
        for method in ("eu-svd", "ri-rv", "ri-m"):
            py = best_time(lambda: rotavg.average(q, methods=method), 5)
            cpp, read = map(float, subprocess.run([exe, raw, str(N), method, "5"], check=True,
                                                  capture_output=True, text=True).stdout.split())
            if method == "eu-svd":
                ref, what = best_time(lambda: Rotation.from_quat(xyzw).mean(), 3) * 1e3, "mean"
            else:
                if karcher_ms is None:
                    karcher_ms = best_time(lambda: karcher(Rotation.from_quat(xyzw)), 3) * 1e3
                ref, what = karcher_ms, "Karcher"
            print("%-8s %10.2f %10.2f %7.3f %10.2f %22s %9.1f" % (
                method, py * 1e3, cpp * 1e3, py / cpp, read * 1e3, "%.2f (%s)" % (ref, what),
                ref / (py * 1e3)))
            want = 5 if method == "eu-svd" else 50
            goals.append("%s >= %dx SciPy's %s: %.1fx, %s" % (
                method, want, what, ref / (py * 1e3), "met" if ref / (py * 1e3) >= want
                else "not met"))
            goals.append("%s within 1.2x of C++: %.3f, %s" % (
                method, py / cpp, "met" if py / cpp <= 1.2 else "not met"))
    small = q[:3].copy()
    for methods in ("eu-svd", "all"):
        rotavg.average(small, methods=methods)
        calls = 20000 if methods == "eu-svd" else 5000
        t = time.perf_counter()
        for _ in range(calls):
            rotavg.average(small, methods=methods)
        us = (time.perf_counter() - t) / calls * 1e6
        print("call overhead, 3 rows, methods=%s: %.1f us per call" % (methods, us))
        if methods == "eu-svd":
            goals.append("3-row call < 20 us: %.1f us, %s" % (us, "met" if us < 20 else "not met"))
    print("goals: " + "; ".join(goals))


if __name__ == "__main__":
    main()
