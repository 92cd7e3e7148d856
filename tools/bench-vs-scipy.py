#!/usr/bin/python3
"""Side-by-side speed of rotavg's methods and SciPy on the same data sets.

Usage: tools/bench-vs-scipy.py BUILD_DIR
Runs BUILD_DIR/tests/bench/bench_methods (Google Benchmark), exports its data
sets as CSV, times SciPy's Rotation.mean (the chordal L2 mean, as eu-svd) and a
SciPy Karcher-mean loop (the Riemannian mean, as ri-m / ri-rv) on them, and
prints ns per rotation with the ratios.
"""
import json
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial.transform import Rotation

from scipy_reference import best_time, karcher


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    bench = f"{build}/tests/bench/bench_methods"
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([bench, "--export-dir", tmp], check=True)
        out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.3",
                              "--benchmark_filter=method/"],
                             check=True, capture_output=True, text=True).stdout
        ours = {}
        for b in json.loads(out)["benchmarks"]:
            _, method, n = b["name"].split("/")
            ours[(method, int(n))] = b["real_time"] * 1e3 / int(n)  # us -> ns per rotation
        scipy = {}
        for n in sorted({n for _, n in ours}):
            wxyz = np.loadtxt(f"{tmp}/bench_{n}.csv", delimiter=",", skiprows=1)
            rots = Rotation.from_quat(wxyz[:, [1, 2, 3, 0]])
            repeat = 3 if n >= 10**6 else 20
            scipy[("mean", n)] = best_time(rots.mean, repeat) * 1e9 / n
            scipy[("karcher", n)] = best_time(lambda: karcher(rots), max(1, repeat // 3)) * 1e9 / n
    print(f"{'method':8} {'N':>8} {'rotavg ns/rot':>14} {'SciPy':>22} {'SciPy ns/rot':>13} {'speed-up':>9}")
    for (method, n), ns in sorted(ours.items(), key=lambda k: (k[0][1], k[0][0])):
        ref = "karcher" if method.startswith("ri-") else "mean"
        label = "Karcher loop" if ref == "karcher" else "Rotation.mean"
        s = scipy[(ref, n)]
        print(f"{method:8} {n:>8} {ns:>14.2f} {label:>22} {s:>13.2f} {s / ns:>8.1f}x")


if __name__ == "__main__":
    main()
