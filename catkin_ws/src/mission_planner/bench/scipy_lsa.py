#!/usr/bin/env python3
"""Times scipy.optimize.linear_sum_assignment on one cost matrix, for munkres_bench.

Usage: scipy_lsa.py FILE ROWS COLS [REPETITIONS]
FILE holds ROWS * COLS raw little-endian float64 values, row-major. Prints
"total=<sum of assigned costs> ms=<median milliseconds>" and exits 0; exits 2 on bad
arguments and 3 if numpy or scipy is missing.
"""
import statistics
import sys
import time


def main(argv):
    if len(argv) not in (4, 5):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import numpy as np
        from scipy.optimize import linear_sum_assignment
    except ImportError as error:
        print(f"scipy_lsa.py: {error}", file=sys.stderr)
        return 3
    path = argv[1]
    rows, cols = int(argv[2]), int(argv[3])
    repetitions = int(argv[4]) if len(argv) == 5 else 5
    cost = np.fromfile(path, dtype="<f8")
    if cost.size != rows * cols:
        print(f"scipy_lsa.py: {path} holds {cost.size} values, expected {rows} x {cols}", file=sys.stderr)
        return 2
    cost = cost.reshape(rows, cols)
    times = []
    for _ in range(max(1, repetitions)):
        start = time.perf_counter()
        row_ind, col_ind = linear_sum_assignment(cost)
        times.append(time.perf_counter() - start)
    total = float(cost[row_ind, col_ind].sum())
    print(f"total={total!r} ms={statistics.median(times) * 1e3:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
