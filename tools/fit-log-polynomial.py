#!/usr/bin/python3
"""Coefficients of the polynomial behind rotavg::detail::log_factor.

log_factor needs f(u) = atan(sqrt(u)) / sqrt(u) for u = tan^2(angle/4) in
[0, 1]. This prints the Chebyshev interpolant of f in x = 2u - 1 (degree 19,
computed in long double at 64 nodes), converted to monomials in x for Horner
evaluation, and the largest relative error of that evaluation in double over
200001 points. Usage: tools/fit-log-polynomial.py [DEGREE]
"""
import sys

import numpy as np
from numpy.polynomial import chebyshev

L = np.longdouble
PI = L("3.14159265358979323846264338327950288")


def f(u):
    u = np.asarray(u, dtype=L)
    r = np.sqrt(u)
    return np.where(u > 0, np.arctan(r) / np.where(r > 0, r, 1), L(1))


def main():
    degree = int(sys.argv[1]) if len(sys.argv) > 1 else 19
    nodes = 64
    k = np.arange(nodes, dtype=L)
    xk = np.cos(PI * (k + L(0.5)) / nodes)
    fk = f((xk + 1) / 2)
    c = np.array([2 / L(nodes) * np.sum(fk * np.cos(PI * j * (k + L(0.5)) / nodes))
                  for j in range(degree + 1)], dtype=L)
    c[0] /= 2
    mono = chebyshev.cheb2poly(c).astype(np.float64)
    xs = np.linspace(-1, 1, 200001)
    p = np.zeros_like(xs)
    for a in mono[::-1]:
        p = p * xs + a
    ref = f((xs.astype(L) + 1) / 2)
    err = float(np.max(np.abs((p.astype(L) - ref) / ref)))
    print(f"// degree {degree}, max relative error {err:.2g}; highest power first")
    for a in mono[::-1]:
        print(f"{a!r},")


if __name__ == "__main__":
    main()
