#!/usr/bin/env python3
"""A synthetic fluid_functionals.csv for the smoke test of contrib/bench/dfg_2d2.py: one
second of cL = sin(2 pi 3 t) and cD = 3.23 + 0.01 sin(2 pi 6 t), sampled every 1e-3 s, in
the columns an ifem run of prm/dfg_2d2.prm writes. The script must find St = D f / U =
0.1 * 3 / 1 = 0.3, cL,max = 1 and cD,max = 3.24 (to the 4 digits it prints)."""
import math

print("time,cD_2,cL_2,p_0,p_1,dp")
for i in range(1001):
    t = i * 1e-3
    cl = math.sin(2 * math.pi * 3 * t)
    cd = 3.23 + 0.01 * math.sin(2 * math.pi * 6 * t)
    print(f"{t:.6f},{cd:.10f},{cl:.10f},0,0,0")
