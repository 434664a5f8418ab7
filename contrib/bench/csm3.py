#!/usr/bin/env python3
"""Turek-Hron CSM3: mean, amplitude and frequency of the tip displacement of a dynamic flag
run (prm/csm3.prm), from its CSV series, against the reference values (Turek & Hron 2006):
u_x = -14.305e-3 +- 14.305e-3 [1.0995], u_y = -63.607e-3 +- 65.160e-3 [1.0995].

Mean and amplitude are (max + min)/2 and (max - min)/2 over the last full period (between
the last two maxima of u_y); the frequency is the inverse of the mean period between
successive maxima of the swing (those above mean + amplitude/2) after the first one.

Usage: contrib/bench/csm3.py [output/csm3/solid_points.csv]
"""
import csv
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "output/csm3/solid_points.csv"
rows = list(csv.DictReader(open(path)))
t = [float(r["time"]) for r in rows]
ux = [float(r["u_x(0)"]) for r in rows]
uy = [float(r["u_y(0)"]) for r in rows]


def maxima(values):
    # interior local maxima, refined by a parabola through the three samples
    peaks = []
    for i in range(1, len(values) - 1):
        if values[i] > values[i - 1] and values[i] >= values[i + 1]:
            a, b, c = values[i - 1], values[i], values[i + 1]
            denominator = a - 2 * b + c
            shift = 0.5 * (a - c) / denominator if denominator != 0 else 0
            peaks.append((t[i] + shift * (t[i + 1] - t[i]), b - 0.25 * (a - c) * shift))
    return peaks


reference = {"u_x": (-14.305e-3, 14.305e-3, 1.0995), "u_y": (-63.607e-3, 65.160e-3, 1.0995)}
peaks_y = maxima(uy)
if len(peaks_y) < 3:
    sys.exit("csm3.py: fewer than three maxima of u_y: run longer")
t0, t1 = peaks_y[-2][0], peaks_y[-1][0]
print("%-4s %12s %12s %10s %12s %12s %10s %10s %10s" % (
    "", "mean", "ref", "err", "amplitude", "ref", "err", "frequency", "err"))
for name, values in (("u_x", ux), ("u_y", uy)):
    window = [v for ti, v in zip(t, values) if t0 <= ti <= t1]
    mean = 0.5 * (max(window) + min(window))
    amplitude = 0.5 * (max(window) - min(window))
    # the swing's maxima only (not the ripples of higher modes), after the first one
    # (u_x has a double maximum near the top of each swing: maxima closer than half the
    # swing period of u_y are one)
    half_period = 0.5 * (t1 - t0)
    peaks = []
    for p in maxima(values):
        if p[1] <= mean + 0.5 * amplitude:
            continue
        if peaks and p[0] - peaks[-1][0] < half_period:
            peaks[-1] = max(peaks[-1], p, key=lambda q: q[1])
        else:
            peaks.append(p)
    peaks = peaks[1:]
    frequency = (len(peaks) - 1) / (peaks[-1][0] - peaks[0][0])
    m, a, f = reference[name]
    print("%-4s %12.5e %12.5e %10.2e %12.5e %12.5e %10.2e %10.5f %10.2e" % (
        name, mean, m, abs(mean - m) / abs(m), amplitude, a, abs(amplitude - a) / a,
        frequency, abs(frequency - f) / f))
print("last period: t = %.4f ... %.4f" % (t0, t1))
