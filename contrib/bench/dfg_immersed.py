#!/usr/bin/env python3
"""The rigid limit of the immersed-body force: DFG 2D-1's drag on an immersed, tethered disk.

Usage: dfg_immersed.py [--ifem PATH] [--out DIR] [--within P] [--csv COARSE FINE]

Runs prm/dfg_2d1_immersed.prm twice, with the fluid mesh 1 and 2 levels finer around the
disk (Mesh adaptation/Levels; the disk refined with it, at a fluid/solid node spacing of
about 1.8; the time step halved with the cells), reads cD of the last step of each
body_force.csv, and prints each against the body-fitted benchmark's cD = 5.57953523384,
the ratio of the two errors (2 for a first-order interface error) and the first-order
Richardson value 2 cD_fine - cD_coarse. With --within P a last line says whether that value
is within P % of the benchmark (yes/no), and the exit status is 1 unless it is. With --csv
the two runs' body_force.csv files are read instead of running ifem.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

DFG_CD = 5.57953523384  # Schaefer & Turek 1996, refined value (../doc/fluid.md)
HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "..", "prm", "dfg_2d1_immersed.prm")


def last_cd(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["time"]), float(rows[-1]["cD"])


def run(ifem, out, levels, solid_refinements, dt):
    directory = os.path.join(out, "levels_%d" % levels)
    start = time.time()
    subprocess.run([ifem, SCENE,
                    "--set", "Mesh adaptation/Levels=%d" % levels,
                    "--set", "Solid grid/Initial global refinements=%d" % solid_refinements,
                    "--set", "Time/Time step=%g" % dt,
                    "--set", "Output/Directory=" + directory],
                   check=True, stdout=subprocess.DEVNULL)
    return os.path.join(directory, "body_force.csv"), time.time() - start


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ifem", default=os.environ.get("IFEM", "ifem"))
    p.add_argument("--out", default="output/dfg_immersed")
    p.add_argument("--within", type=float, default=None)
    p.add_argument("--csv", nargs=2, metavar=("COARSE", "FINE"))
    a = p.parse_args()

    if a.csv:
        files, walls = a.csv, [None, None]
    else:
        coarse, t_coarse = run(a.ifem, a.out, 1, 3, 1e-2)
        fine, t_fine = run(a.ifem, a.out, 2, 4, 5e-3)
        files, walls = [coarse, fine], [t_coarse, t_fine]
    values = []
    for name, path, wall in zip(["Levels 1", "Levels 2"], files, walls):
        t, cd = last_cd(path)
        values.append(cd)
        print("%s: cD = %.5f at t = %g, %+.2f %% against DFG 2D-1's %.5f%s"
              % (name, cd, t, 100 * (cd / DFG_CD - 1), DFG_CD,
                 "" if wall is None else ", wall %.0f s" % wall))
    e_coarse, e_fine = values[0] - DFG_CD, values[1] - DFG_CD
    print("error ratio coarse / fine: %.2f (first order: 2)" % (e_coarse / e_fine))
    richardson = 2 * values[1] - values[0]
    error = 100 * (richardson / DFG_CD - 1)
    print("first-order Richardson value: cD = %.5f, %+.2f %%" % (richardson, error))
    if a.within is not None:
        ok = abs(error) <= a.within
        print("within %g %% of DFG 2D-1: %s" % (a.within, "yes" if ok else "no"))
        sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
