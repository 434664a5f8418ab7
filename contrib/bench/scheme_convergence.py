#!/usr/bin/env python3
"""The explicit and the semi-implicit coupling converge to each other as dt -> 0.

Runs one scene with both couplings at a sequence of time steps (each half the last), reads
the last row of each run's solid_quantities.csv (the disk's centroid velocity at the end
time, or a tracked point's) and prints, per time step, both values, their gap and the
observed order log2(gap(2 dt) / gap(dt)). The two schemes differ in the coupling's time
discretisation only (the explicit one lags the force by a step, the semi-implicit one takes
it at the new velocity), so the gap is first order in dt.

Usage: scheme_convergence.py [--ifem build/ifem] [--scene prm/falling_disk.prm]
           [--steps 4e-4,2e-4,1e-4,5e-5] [--end 0.008] [--column centroid_vy]
           [--set KEY=VALUE ...] [--expect-order P --tolerance T]
With --expect-order, exits with status 1 unless the last observed order is within T of P.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run(ifem, scene, sets, scheme, dt, end, column):
    with tempfile.TemporaryDirectory() as work:
        args = [ifem, scene, "--no-timing"]
        for s in sets + [f"IFEM/Coupling scheme={scheme}", f"Time/Time step={dt}",
                         f"Time/End time={end}", "Output/Interval=0",
                         "Output/Progress interval=0", f"Output/Directory={work}"]:
            args += ["--set", s]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{scheme} at dt = {dt} failed:\n{p.stdout[-600:]}{p.stderr[-600:]}")
        rows = list(csv.DictReader(open(os.path.join(work, "solid_quantities.csv"))))
        return float(rows[-1][column])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ifem", default=os.environ.get("IFEM", os.path.join(ROOT, "build", "ifem")))
    p.add_argument("--scene", default=os.path.join(ROOT, "prm", "falling_disk.prm"))
    p.add_argument("--steps", default="4e-4,2e-4,1e-4,5e-5")
    p.add_argument("--end", default="0.008")
    p.add_argument("--column", default="centroid_vy")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--expect-order", type=float)
    p.add_argument("--tolerance", type=float, default=0.25)
    a = p.parse_args()
    steps = [float(s) for s in a.steps.split(",")]
    print(f"{'dt':>10s} {'explicit':>14s} {'semi-implicit':>14s} {'gap':>11s} {'order':>6s}")
    gaps, order = [], None
    for dt in steps:
        e = run(a.ifem, a.scene, a.set, "explicit", dt, a.end, a.column)
        s = run(a.ifem, a.scene, a.set, "semi-implicit", dt, a.end, a.column)
        gaps.append(abs(e - s))
        order = math.log2(gaps[-2] / gaps[-1]) if len(gaps) > 1 and gaps[-1] > 0 else None
        print(f"{dt:10.3g} {e:14.8g} {s:14.8g} {gaps[-1]:11.3e} "
              f"{'' if order is None else f'{order:6.2f}'}")
    if a.expect_order is not None:
        inside = order is not None and abs(order - a.expect_order) <= a.tolerance
        print(f"observed order {order:.2f}, expected {a.expect_order} +- {a.tolerance}: "
              f"{'yes' if inside else 'no'}")
        sys.exit(0 if inside else 1)


if __name__ == "__main__":
    main()
