"""What tools/bench-vs-scipy.py and tools/bench-python.py time rotavg against:
the best wall time of a few runs, and SciPy's Riemannian (Karcher) mean loop."""
import time

import numpy as np
from scipy.spatial.transform import Rotation


def best_time(fn, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def karcher(rots, tol=1e-12, max_iter=100):
    """The Karcher mean of a Rotation stack: Rotation.mean, then steps of the mean log."""
    mean = rots.mean()
    for _ in range(max_iter):
        step = (mean.inv() * rots).as_rotvec().mean(axis=0)
        mean = mean * Rotation.from_rotvec(step)
        if np.linalg.norm(step) < tol:
            break
    return mean
