#!/usr/bin/python3
"""What a family-wise outlier cut allows at small n (issue 29), analytically.

Usage: tools/outlier-power.py [--level A]
A planted sample at Mahalanobis distance d from a Gaussian cloud of m inliers (n = m + k
samples, k = 5% of n) tested against their sample mean and covariance, the best a test that
holds a family-wise level can do when the covariance is estimated: its squared distance
scaled, m d^2 (m - 3)/(3 (m - 1)), is a noncentral F(3, m - 3; m d^2) (Hotelling's T^2), and
the cut is the prediction form (m + 1)/m T^2(3, m - 1) at the Sidak level
alpha_n = 1 - (1 - alpha)^(1/n), as core/src/outliers.cpp. Prints the cut, the share of such
samples found at each definition of "5 sigma", and the d that 95% needs.
"""
import sys

import numpy as np
from scipy import stats

level = float(sys.argv[2]) if len(sys.argv) > 2 and sys.argv[1] == "--level" else 0.01
chi_tail = np.sqrt(stats.chi2.isf(2 * stats.norm.sf(5), 3))
rows = [("d 5", 5.0), ("5 sigma chi2 tail", chi_tail), ("d 6", 6.0),
        ("5 sigma per axis", 5 * np.sqrt(3))]
print(f"level {level}; the chi2_3 distance of a two-sided 5-sigma tail is {chi_tail:.3f}")
print("| n | m | cut (F) | cut (chi2, known covariance) | "
      + " | ".join(f"{name} (d {d:.2f})" for name, d in rows) + " | d for 95% |")
print("|---" * (5 + len(rows)) + "|")
for n in (30, 100):
    m = n - max(1, round(0.05 * n))
    tail = -np.expm1(np.log1p(-level) / n)
    c2 = (m + 1) / m * 3 * (m - 1) / (m - 3) * stats.f.isf(tail, 3, m - 3)

    def power(d):
        return stats.ncf.sf(m * c2 * (m - 3) / (3 * (m - 1)), 3, m - 3, m * d * d)

    lo, hi = 1.0, 30.0
    for _ in range(60):
        lo, hi = ((lo + hi) / 2, hi) if power((lo + hi) / 2) < 0.95 else (lo, (lo + hi) / 2)
    print(f"| {n} | {m} | {np.sqrt(c2):.3f} | {np.sqrt(stats.chi2.isf(tail, 3)):.3f} | "
          + " | ".join(f"{100 * power(d):.1f}%" for _, d in rows) + f" | {hi:.2f} |")
