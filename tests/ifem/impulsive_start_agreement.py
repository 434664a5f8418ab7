#!/usr/bin/env python3
"""After an impulsive start the explicit and the semi-implicit coupling agree (doc/fluid.md).

Usage: impulsive_start_agreement.py IFEM PRM

Runs PRM (tests/ifem/leaflet_impulsive_start.prm: the leaflet, the inflow switched on at t = 0)
with the explicit coupling at dt = 5e-6 (converged: 2.5e-6 changes the tip's u_y by 0.02 %
at most) and with the semi-implicit one at dt = 2.5e-5, and compares the tip's displacement
at t = 0.5, 1, 2, 4 ms. The two schemes differ in the coupling's time discretisation only,
so they converge to each other at first order in dt (measured gap in u_y 0.10 %, 0.035 %,
0.016 % at dt = 1e-4, 2.5e-5, 1e-5 against the explicit run at 2.5e-6). Asserted: u_y
within 0.1 % and u_x within 3 % (u_x is 50-100 times smaller; measured at most 0.053 % and
1.8 %). With BDF2's history reaching across the semi-implicit coupling's first step (the
start before doc/fluid.md's fix) the gap does not close as dt -> 0: 1.17-1.27 % in u_y and
31-47 % in u_x here, 1.2-1.3 % at dt = 1e-5. Prints one line per time and "agree: yes" or
"no"; exits with status 1 unless they agree.
"""
import csv
import os
import subprocess
import sys
import tempfile

ifem, source = sys.argv[1:3]
TIMES = [5e-4, 1e-3, 2e-3, 4e-3]


def run(tmp, name, scheme, dt):
    work = os.path.join(tmp, name)
    args = [ifem, "--no-timing", prm, "--set", f"Output/Directory={work}",
            "--set", f"IFEM/Coupling scheme={scheme}", "--set", f"Time/Time step={dt}"]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{scheme} at dt = {dt} failed:\n{p.stdout[-800:]}{p.stderr[-800:]}")
    rows = list(csv.DictReader(open(os.path.join(work, "solid_quantities.csv"))))
    x0, y0 = float(rows[0]["x(0)"]), float(rows[0]["y(0)"])
    tip = {}
    for r in rows:
        t = float(r["time"])
        for s in TIMES:
            if abs(t - s) < 1e-9:
                tip[s] = (float(r["x(0)"]) - x0, float(r["y(0)"]) - y0)
    if len(tip) != len(TIMES):
        sys.exit(f"{scheme}: missing times in solid_quantities.csv")
    return tip


with tempfile.TemporaryDirectory() as tmp:
    prm = os.path.join(tmp, os.path.basename(source))
    with open(source) as f, open(prm, "w") as g:
        g.write(f.read().replace("@SOURCE_DIR@", os.path.dirname(os.path.abspath(source))))
    explicit = run(tmp, "explicit", "explicit", 5e-6)
    semi = run(tmp, "semi", "semi-implicit", 2.5e-5)
ok = True
for t in TIMES:
    (ex, ey), (sx, sy) = explicit[t], semi[t]
    gx, gy = abs(sx - ex) / abs(ex), abs(sy - ey) / abs(ey)
    inside = gy < 1e-3 and gx < 3e-2
    ok = ok and inside
    print(f"t = {t:g}: u_y explicit {ey:.7e} semi-implicit {sy:.7e} gap {100 * gy:.3f} %; "
          f"u_x gap {100 * gx:.2f} %: {'yes' if inside else 'no'}")
print("agree:", "yes" if ok else "no")
sys.exit(0 if ok else 1)
