#!/usr/bin/env python3
"""DFG 2D-2 (Re = 100): cD,max, cL,max and the Strouhal number from a run's CSV time series.

Usage: contrib/bench/dfg_2d2.py [output/dfg_2d2/fluid_functionals.csv] [window (s), default 1]

Uses the last `window` seconds of the series (a few shedding periods). St = D f / U_mean with
D = 0.1, U_mean = 1; f from the up-crossings of cL through its mean (linear interpolation).
Reference intervals (Schaefer & Turek 1996): cD,max [3.22, 3.24], cL,max [0.99, 1.01],
St [0.295, 0.305].
"""
import csv
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "output/dfg_2d2/fluid_functionals.csv"
window = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0

with open(path) as f:
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
t_end = rows[-1]["time"]
last = [r for r in rows if r["time"] >= t_end - window]
t = [r["time"] for r in last]
cd = [r["cD_2"] for r in last]
cl = [r["cL_2"] for r in last]

mean_cl = sum(cl) / len(cl)
crossings = []
for i in range(1, len(cl)):
    a, b = cl[i - 1] - mean_cl, cl[i] - mean_cl
    if a < 0 <= b:
        crossings.append(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a))
if len(crossings) < 2:
    sys.exit("dfg_2d2: fewer than two periods in the last %g s: is the shedding developed?" % window)
period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
strouhal = 0.1 / period

def check(value, lo, hi):
    return "inside" if lo <= value <= hi else "OUTSIDE"

print("series: %s, t in [%.3f, %.3f], %d periods" % (path, t[0], t[-1], len(crossings) - 1))
print("cD,max = %.4f   reference [3.22, 3.24]   %s" % (max(cd), check(max(cd), 3.22, 3.24)))
print("cL,max = %.4f   reference [0.99, 1.01]   %s" % (max(cl), check(max(cl), 0.99, 1.01)))
print("St     = %.4f   reference [0.295, 0.305] %s" % (strouhal, check(strouhal, 0.295, 0.305)))
