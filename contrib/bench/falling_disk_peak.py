#!/usr/bin/env python3
"""The peak downward velocity of the paper's falling disk (prm/falling_disk.prm, Table 1).

Usage: falling_disk_peak.py CSV [CSV ...] [--within PERCENT] [--reference V]

Each CSV is a run's solid_quantities.csv; the peak is the largest downward centroid
velocity -min(centroid_vy) and the time it is reached. Given several runs, in the order of
a refinement sequence (each level once finer than the one before), the script prints the
changes from level to level and, from the last two or three levels, the first-order
Richardson value 2 v_2 - v_1 and Aitken's value v_3 + (v_3 - v_2)^2 / ((v_2 - v_1) - (v_3 - v_2)),
which takes the observed ratio of the changes instead of 2.

--within PERCENT compares the last run's peak with --reference (default 14.41 cm/s, the
middle of the two extrapolations of doc/ifem.md's sequence with the nodes as coupling
points and the disk refined with the fluid, levels A2-A4: Aitken 14.389, Richardson of A3
and A4 14.429) and prints "within P % of the converged peak: yes" or "no".
"""

import argparse
import csv
import sys

CONVERGED_PEAK = 14.41


def peak(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    fastest = min(rows, key=lambda row: float(row["centroid_vy"]))
    return -float(fastest["centroid_vy"]), float(fastest["time"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--within", type=float, help="percent")
    parser.add_argument("--reference", type=float, default=CONVERGED_PEAK)
    args = parser.parse_args()

    peaks = []
    for path in args.csv:
        v, t = peak(path)
        change = ""
        if peaks:
            change = f", change {100 * (v / peaks[-1] - 1):+.3f} %"
        print(f"{path}: peak {v:.5f} cm/s at t = {t:.4f}{change}")
        peaks.append(v)
    if len(peaks) >= 2:
        print(f"Richardson of the last two: {2 * peaks[-1] - peaks[-2]:.5f}")
    if len(peaks) >= 3:
        d1, d2 = peaks[-2] - peaks[-3], peaks[-1] - peaks[-2]
        if d1 != d2:
            print(f"Aitken of the last three: {peaks[-1] + d2 * d2 / (d1 - d2):.5f}"
                  f" (ratio of the changes {d1 / d2:.2f})")
    if args.within is not None:
        error = 100 * (peaks[-1] / args.reference - 1)
        print(f"against the converged peak {args.reference}: {error:+.3f} %")
        verdict = "yes" if abs(error) <= args.within else "no"
        print(f"within {args.within:g} % of the converged peak: {verdict}")


if __name__ == "__main__":
    main()
