#!/usr/bin/env python3
"""Turek-Hron FSI1-3 from an IFEM run's output: the displacement of point A and the drag and
lift of the cylinder and the flag, against the benchmark's values.

Usage: turek_hron.py CASE DIRECTORY [--wall SECONDS] [--within-drag PERCENT]

CASE is fsi1, fsi2 or fsi3; DIRECTORY holds the run's solid_quantities.csv (point 0 of
Solid/Tracked points is A = (0.6, 0.2)) and body_force.csv (Flow functionals/Immersed body
force: Fx_body, Fy_body are drag and lift). Displacements are printed in 1e-3 m, forces in
N/m.

FSI1 is steady: the values of the last row, and how much each changed over the last 10 %
of the run (a measure of how steady it is; a change above 0.5 % of the value is flagged
NOT steady). FSI2 and FSI3 oscillate: over the last full period of u_y(A) (between its
last two maxima) mean = (max + min) / 2 and amplitude = (max - min) / 2 of each quantity,
and its frequency: that of the sine fitted in least squares over the last three periods
(searched near the u_y period's frequency for u_y and lift, twice it for u_x and drag). The
flag's force has step-to-step spikes while it sweeps the fluid grid, so each series is
first smoothed by a centred moving average over 1/50 of the period (which lowers a sine at
twice the frequency by 0.3 %); the spikes' size, the rms of the raw series minus the
smoothed one, is printed. Each is compared with Turek and Hron (2006) and, for FSI2/FSI3,
with the refined FEATFLOW values (../shared/reference/benchmarks.md, sections 4 and 7). The
last line is
  CASE u_y(A) error E % , drag error E % , wall W s
with the amplitudes' errors against the 2006 values for FSI2/FSI3 (the wall time as given,
or 'n/a').
"""
import argparse
import csv
import math
import os
import sys

# mean, amplitude, frequency; displacements in 1e-3 m
REFERENCE_2006 = {
    "fsi1": {"u_x": (0.0227,), "u_y": (0.8209,), "drag": (14.295,), "lift": (0.7638,)},
    "fsi2": {"u_x": (-14.58, 12.44, 3.8), "u_y": (1.23, 80.6, 2.0),
             "drag": (208.83, 73.75, 3.8), "lift": (0.88, 234.2, 2.0)},
    "fsi3": {"u_x": (-2.69, 2.53, 10.9), "u_y": (1.48, 34.38, 5.3),
             "drag": (457.3, 22.66, 10.9), "lift": (2.22, 149.78, 5.3)},
}
REFERENCE_REFINED = {
    "fsi2": {"u_x": (-14.85, 12.70, 3.86), "u_y": (1.30, 81.6, 1.93),
             "drag": (215.06, 77.65, None), "lift": (0.61, 237.8, None)},
    "fsi3": {"u_x": (-2.88, 2.72, 10.93), "u_y": (1.47, 34.99, 5.46),
             "drag": (460.5, 27.74, None), "lift": (2.50, 153.91, None)},
}
A = (0.6, 0.2)


def read(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items() if v not in (None, "")}
                for r in csv.DictReader(f)]


def series(directory):
    solid = read(os.path.join(directory, "solid_quantities.csv"))
    forces = {r["time"]: r for r in read(os.path.join(directory, "body_force.csv"))}
    t, values = [], {"u_x": [], "u_y": [], "drag": [], "lift": []}
    for r in solid:
        f = forces.get(r["time"])
        if f is None:
            continue  # the first row (t = 0) has no force yet
        t.append(r["time"])
        values["u_x"].append(1e3 * (r["x(0)"] - A[0]))
        values["u_y"].append(1e3 * (r["y(0)"] - A[1]))
        values["drag"].append(f["Fx_body"])
        values["lift"].append(f["Fy_body"])
    if not t:
        sys.exit("turek_hron.py: no rows with both the tip and the force in " + directory)
    return t, values


def maxima(t, v):
    """Interior local maxima, refined by a parabola through three samples."""
    peaks = []
    for i in range(1, len(v) - 1):
        if v[i] > v[i - 1] and v[i] >= v[i + 1]:
            a, b, c = v[i - 1], v[i], v[i + 1]
            d = a - 2 * b + c
            s = 0.5 * (a - c) / d if d != 0 else 0
            peaks.append((t[i] + s * (t[i + 1] - t[i]), b - 0.25 * (a - c) * s))
    return peaks


def error(value, reference):
    return 100 * (value / reference - 1) if reference else float("nan")


def steady(case, t, values):
    t_from = t[-1] - 0.1 * (t[-1] - t[0])
    i_from = next(i for i, ti in enumerate(t) if ti >= t_from)
    print("%s at t = %g (change over the last 10 %% of the run, from t = %g):"
          % (case.upper(), t[-1], t[i_from]))
    errors = {}
    for name in ("u_x", "u_y", "drag", "lift"):
        v, ref = values[name][-1], REFERENCE_2006[case][name][0]
        change = v - values[name][i_from]
        errors[name] = error(v, ref)
        settled = abs(change) <= 0.005 * abs(v)
        print("  %-5s %12.5g  (change %+.3g)  reference %10.5g  error %+7.2f %%%s"
              % (name, v, change, ref, errors[name],
                 "" if settled else "  NOT steady (changed by more than 0.5 %)"))
    return errors["u_y"], errors["drag"]


def smoothed(v, half):
    """Centred moving average over 2 half + 1 samples (fewer at the ends)."""
    prefix = [0.0]
    for x in v:
        prefix.append(prefix[-1] + x)
    out = []
    for i in range(len(v)):
        lo, hi = max(0, i - half), min(len(v), i + half + 1)
        out.append((prefix[hi] - prefix[lo]) / (hi - lo))
    return out


def dominant_frequency(t, v, f_guess):
    """The frequency in [0.6, 1.4] f_guess (grid of 0.1 %) of the sine a + b cos(2 pi f t) +
    c sin(2 pi f t) that fits v best in least squares (unlike the peak of |DFT|, not biased
    by the negative frequency's leakage over a window of a few periods), refined by a
    parabola through the three smallest residuals."""
    grid = [f_guess * (0.6 + 0.001 * k) for k in range(801)]
    n = len(v)
    sv, svv = sum(v), sum(x * x for x in v)
    residual = []
    for f in grid:
        w = 2 * math.pi * f
        cs = [(math.cos(w * ti), math.sin(w * ti)) for ti in t]
        sc = sum(c for c, _ in cs)
        ss = sum(s for _, s in cs)
        scc = sum(c * c for c, _ in cs)
        sss = sum(s * s for _, s in cs)
        scs = sum(c * s for c, s in cs)
        svc = sum(x * c for x, (c, _) in zip(v, cs))
        svs = sum(x * s for x, (_, s) in zip(v, cs))
        # normal equations of (1, cos, sin); residual = |v|^2 - coefficients . right side
        A = [[n, sc, ss], [sc, scc, scs], [ss, scs, sss]]
        r = [sv, svc, svs]
        coefficients = solve3(A, r)
        residual.append(svv - sum(a * b for a, b in zip(coefficients, r)))
    k = min(range(1, len(grid) - 1), key=lambda i: residual[i])
    a, b, c = residual[k - 1], residual[k], residual[k + 1]
    d = a - 2 * b + c
    return grid[k] + (0.5 * (a - c) / d if d != 0 else 0) * (grid[1] - grid[0])


def solve3(A, r):
    """x with A x = r (3 x 3, Cramer's rule)."""
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(A)
    x = []
    for j in range(3):
        m = [row[:] for row in A]
        for i in range(3):
            m[i][j] = r[i]
        x.append(det(m) / d)
    return x


def periodic(case, t, values):
    peaks_y = maxima(t, values["u_y"])
    if len(peaks_y) < 4:
        print("%s at t = %g: fewer than four maxima of u_y(A), not periodic yet (run longer);"
              " the last values:" % (case.upper(), t[-1]))
        for name in ("u_x", "u_y", "drag", "lift"):
            print("  %-5s %12.5g" % (name, values[name][-1]))
        return float("nan"), float("nan")
    t0, t1 = peaks_y[-2][0], peaks_y[-1][0]
    start = peaks_y[-4][0]
    i_start = next(i for i, ti in enumerate(t) if ti >= start)
    period = t1 - t0
    half = max(1, int(round(period / 50 / (t[-1] - t[-2]) / 2)))
    print("%s over the last period t = %.4f ... %.4f (mean +- amplitude [frequency], "
          "the frequency over t = %.4f ... %.4f; smoothed over %d samples):"
          % (case.upper(), t0, t1, start, t1, 2 * half + 1))
    errors = {}
    for name in ("u_x", "u_y", "drag", "lift"):
        raw = values[name]
        v = smoothed(raw, half)
        window = [vi for ti, vi in zip(t, v) if t0 <= ti <= t1]
        mean, amplitude = 0.5 * (max(window) + min(window)), 0.5 * (max(window) - min(window))
        spikes = math.sqrt(sum((r - vi) ** 2 for ti, r, vi in zip(t, raw, v)
                               if t0 <= ti <= t1) / len(window))
        per_period = 1 if name in ("u_y", "lift") else 2
        t_fit = [ti for ti in t[i_start:] if ti <= t1]
        frequency = dominant_frequency(t_fit, v[i_start:i_start + len(t_fit)],
                                       per_period / period)
        line = "  %-5s %10.4g +- %9.4g [%6.3f]" % (name, mean, amplitude, frequency)
        for label, table in (("2006", REFERENCE_2006), ("refined", REFERENCE_REFINED)):
            m, a, f = table[case][name]
            line += ("   %s: amplitude %+6.2f %%, frequency %s" % (
                label, error(amplitude, a),
                "%+6.2f %%" % error(frequency, f) if f else "n/a"))
        line += "   spikes %.2g rms" % spikes
        print(line)
        errors[name] = error(amplitude, REFERENCE_2006[case][name][1])
    return errors["u_y"], errors["drag"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", choices=sorted(REFERENCE_2006))
    p.add_argument("directory")
    p.add_argument("--wall", type=float, default=None)
    p.add_argument("--within-drag", type=float, default=None, metavar="PERCENT",
                   help="also print whether the drag's error (the last line's) is within "
                        "PERCENT of the 2006 value, and exit with status 1 if not")
    a = p.parse_args()
    t, values = series(a.directory)
    e_y, e_drag = (steady if a.case == "fsi1" else periodic)(a.case, t, values)
    wall = "%.0f" % a.wall if a.wall is not None else "n/a"
    within = None
    if a.within_drag is not None:
        within = abs(e_drag) <= a.within_drag
        print("drag within %g %% of the benchmark: %s" % (a.within_drag,
                                                         "yes" if within else "no"))
    print("%s u_y(A) error %+.2f %% , drag error %+.2f %% , wall %s s"
          % (a.case.upper(), e_y, e_drag, wall))
    if within is False:
        sys.exit(1)


if __name__ == "__main__":
    main()
