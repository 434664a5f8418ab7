#!/usr/bin/python3
"""How far a run's tracked point 0 (the leaflet's tip) is from a reference run's over their
common time span: max over t of |u(t) - u_ref(t)| (the other run interpolated linearly onto
the reference's times), relative to max over t of |u_ref(t)|, and the same for each
component, with the time where it is largest; also the values at the last common time.
For comparing the semi-implicit coupling against an explicit run at a time step below the
explicit bound (doc/ifem.md).

Usage: tip_difference.py REFERENCE.csv OTHER.csv [OTHER.csv ...]
       (solid_quantities.csv files; /usr/bin/python3)
"""
import bisect
import csv
import math
import sys


def read(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(v) for v in r] for r in reader]
    v = header.index("vx(0)")  # the point's x, y are the two columns before its vx
    # a restarted or repeated row (the last one is written twice at the end) is dropped
    times, u = [], []
    x0, y0 = rows[0][v - 2], rows[0][v - 1]
    for r in rows:
        if times and r[0] <= times[-1]:
            continue
        times.append(r[0])
        u.append((r[v - 2] - x0, r[v - 1] - y0))
    return times, u


def interpolate(times, u, t):
    i = bisect.bisect_left(times, t)
    if i < len(times) and times[i] == t:
        return u[i]
    a, b = times[i - 1], times[i]
    w = (t - a) / (b - a)
    return tuple((1 - w) * p + w * q for p, q in zip(u[i - 1], u[i]))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    t_ref, u_ref = read(sys.argv[1])
    print("%-40s %8s %10s %10s %10s %10s %12s %12s" %
          ("run", "t_end", "max|du|", "at t", "max|du_x|", "max|du_y|", "u_x(t_end)", "u_y(t_end)"))
    scale = max(math.hypot(*p) for p in u_ref)
    scale_c = [max(abs(p[c]) for p in u_ref) for c in (0, 1)]
    print("%-40s %8.4g %10s %10s %10s %10s %12.6g %12.6g" %
          (sys.argv[1][-40:], t_ref[-1], "", "", "", "", u_ref[-1][0], u_ref[-1][1]))
    for path in sys.argv[2:]:
        t, u = read(path)
        end = min(t[-1], t_ref[-1])
        worst, worst_t = 0.0, 0.0
        worst_c = [0.0, 0.0]
        last = None
        for tr, ur in zip(t_ref, u_ref):
            if tr < t[0] or tr > end:
                continue
            p = interpolate(t, u, tr)
            d = math.hypot(p[0] - ur[0], p[1] - ur[1])
            if d > worst:
                worst, worst_t = d, tr
            for c in (0, 1):
                worst_c[c] = max(worst_c[c], abs(p[c] - ur[c]))
            last = (tr, p, ur)
        tr, p, ur = last
        print("%-40s %8.4g %9.2f%% %10.4g %9.2f%% %9.2f%% %12.6g %12.6g" %
              (path[-40:], tr, 100 * worst / scale, worst_t, 100 * worst_c[0] / scale_c[0],
               100 * worst_c[1] / scale_c[1], p[0], p[1]))


if __name__ == "__main__":
    main()
