#!/usr/bin/env python3
"""The semi-implicit coupling's two solvers give the same numbers on a scene.

Usage: solver_paths_agree.py IFEM PRM END_TIME [--set SECTION/NAME=VALUE ...]

Runs PRM to END_TIME with IFEM/Semi-implicit solver = gmres and = capacitance (the other
--set arguments passed to both) and compares, at the end, the velocity of the tracked point
0 (the CSV's positions have too few digits for a displacement of 1e-8), the solid's
centroid velocity and the force on the body (body_force.csv's Fx_body, Fy_body). The two
paths solve the same linear system of every step, one by GMRES preconditioned by a
factorisation of the whole matrix (to 'Semi-implicit tolerance', 1e-10 by default), the
other exactly through the capacitance matrix, so they may differ by the GMRES tolerance
alone: asserted, relative gaps below 1e-6. Prints each quantity of each path (for the
record; only their agreement is asserted), their gap, and "agree: yes" or "no"; exits with
status 1 unless they agree.
"""
import csv
import os
import subprocess
import sys
import tempfile

ifem, prm, end = sys.argv[1:4]
extra = sys.argv[4:]
PATHS = ("gmres", "capacitance")


def last_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows[-1]


def run(tmp, path):
    work = os.path.join(tmp, path)
    args = [ifem, "--no-timing", prm, "--set", f"Output/Directory={work}",
            "--set", "Output/Interval=0", "--set", f"Time/End time={end}",
            "--set", f"IFEM/Semi-implicit solver={path}"] + extra
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{path} failed:\n{p.stdout[-800:]}{p.stderr[-800:]}")
    last = last_row(os.path.join(work, "solid_quantities.csv"))
    force = last_row(os.path.join(work, "body_force.csv"))
    return {"time": float(last["time"]),
            "v_x(0)": float(last["vx(0)"]),
            "v_y(0)": float(last["vy(0)"]),
            "centroid v_x": float(last["centroid_vx"]),
            "centroid v_y": float(last["centroid_vy"]),
            "drag": float(force["Fx_body"]),
            "lift": float(force["Fy_body"])}


with tempfile.TemporaryDirectory() as tmp:
    values = {path: run(tmp, path) for path in PATHS}
a, b = (values[p] for p in PATHS)
print(f"t = {a['time']:g} (both paths: {b['time']:g})")
ok = a["time"] == b["time"]
for name in a:
    if name == "time":
        continue
    gap = abs(a[name] - b[name]) / max(abs(a[name]), abs(b[name]), 1e-300)
    inside = gap < 1e-6
    ok = ok and inside
    print(f"  {name:13s} {PATHS[0]} {a[name]:.6e}  {PATHS[1]} {b[name]:.6e}  "
          f"relative gap {gap:.0e}: {'yes' if inside else 'no'}")
print("agree:", "yes" if ok else "no")
sys.exit(0 if ok else 1)
