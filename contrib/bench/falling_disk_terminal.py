#!/usr/bin/env python3
"""Terminal velocity of the falling disk from an IFEM run's solid_quantities.csv.

Usage: falling_disk_terminal.py CSV [--mu 10] [--t0 0.05] [--within P]

The centroid velocity of a disk settling in a channel approaches its terminal value
exponentially (the flow across the channel develops on the viscous time W^2 rho / mu).
The script takes the samples with t >= t0 whose centre is 2 <= y <= 3 (at least one
channel width from the end walls), and extrapolates v(t) = v_inf + A q^t by Aitken's
delta-squared rule on three equally spaced samples (the last one and two earlier ones).
It prints the last velocity, the extrapolated one, Eq. 24 and the relative errors, and
(for r / L = 1/4) the error against the exact Stokes value; both references come from
falling_disk_reference.py. With --within P, a last line says whether the extrapolated
velocity is within P % of Eq. 24 (yes/no), and the exit status is 1 unless it is.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import falling_disk_reference as reference  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    reference.add_arguments(p)
    p.add_argument("--t0", type=float, default=0.05)
    p.add_argument("--within", type=float, default=None,
                   help="a percentage: say whether the extrapolation is within it of Eq. 24")
    a = p.parse_args()

    with open(a.csv) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    window = [r for r in rows if r["time"] >= a.t0 - 1e-12 and 2 <= r["centroid_y"] <= 3]
    if len(window) < 3:
        sys.exit("fewer than three samples with t >= t0 and 2 <= y <= 3 in " + a.csv)
    last = window[-1]
    t_mid = 0.5 * (window[0]["time"] + last["time"])
    mid = min(window, key=lambda r: abs(r["time"] - t_mid))
    first = min(window, key=lambda r: abs(r["time"] - (2 * mid["time"] - last["time"])))
    v0, v1, v2 = (-r["centroid_vy"] for r in (first, mid, last))
    denominator = v2 - 2 * v1 + v0
    v_inf = v2 - (v2 - v1) ** 2 / denominator if abs(denominator) > 1e-14 * abs(v2) else v2
    ref = reference.eq24(**reference.arguments_of(a))
    print(f"samples t = {first['time']:.4g}, {mid['time']:.4g}, {last['time']:.4g}: "
          f"v = {v0:.6g}, {v1:.6g}, {v2:.6g}")
    print(f"terminal velocity: last {v2:.6g}, extrapolated {v_inf:.6g}; Eq. 24 {ref:.6g}")
    print(f"relative error: last {v2 / ref - 1:+.4%}, extrapolated {v_inf / ref - 1:+.4%}")
    if abs(a.r / a.L - 0.25) < 1e-12:
        exact = reference.exact_stokes(**reference.arguments_of(a))
        print(f"against the exact Stokes value {exact:.6g}: extrapolated {v_inf / exact - 1:+.4%}")
    print(f"Re = rho u d / mu = {a.rho * v_inf * 2 * a.r / a.mu:.4g}")
    if a.within is not None:
        inside = abs(v_inf / ref - 1) <= a.within / 100
        print(f"within {a.within:g} % of Eq. 24: {'yes' if inside else 'no'}")
        sys.exit(0 if inside else 1)


if __name__ == "__main__":
    main()
