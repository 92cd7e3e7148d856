#!/usr/bin/env python3
"""Writes a large quat-wxyz CSV (random unit quaternions, 17 significant digits)
for timing the reader: make-large-quat-csv.py OUT.csv [ROWS=1000000] [SEED=1]."""
import math
import random
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    rows = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    with open(out, "w") as f:
        f.write("# random unit quaternions for the reader benchmark\nqw,qx,qy,qz\n")
        for _ in range(rows):
            q = [rng.gauss(0.0, 1.0) for _ in range(4)]
            n = math.sqrt(sum(c * c for c in q))
            f.write(",".join("%.17g" % (c / n) for c in q) + "\n")


if __name__ == "__main__":
    main()
