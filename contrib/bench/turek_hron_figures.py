#!/usr/bin/python3
"""Pictures of Turek-Hron runs (doc/turek_hron.md): the tip's displacement over time against
the benchmark's band, and the flag with the vorticity at several phases of a period.

Needs matplotlib, and for the vorticity VTK's Python module (`bash
contrib/install-dependencies.sh --plots`; run with /usr/bin/python3).

  turek_hron_figures.py tip OUT.png CASE LABEL=DIR ...  # u_x(A), u_y(A) against the band
  turek_hron_figures.py phases OUT.png DIR [RECORDS]    # vorticity and the flag

CASE is fsi1, fsi2 or fsi3; DIR an output directory of an ifem run of
prm/turek_hron_CASE.prm (solid_quantities.csv; for phases fluid.pvd and solid.pvd);
RECORDS a comma-separated list of record numbers of solid.pvd (default: the last four).
The band of FSI2/FSI3 is mean +- amplitude of Turek and Hron (2006) and of the refined
FEATFLOW values (turek_hron.py's tables); FSI1's is its steady value.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import turek_hron  # noqa: E402


def tip(out, case, runs):
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for label, directory in runs:
        with open(os.path.join(directory, "solid_quantities.csv")) as f:
            rows = list(csv.DictReader(f))
        t = np.array([float(r["time"]) for r in rows])
        for ax, key, origin in ((axes[0], "x(0)", turek_hron.A[0]),
                                (axes[1], "y(0)", turek_hron.A[1])):
            ax.plot(t, [1e3 * (float(r[key]) - origin) for r in rows], lw=0.8, label=label)
    for ax, name in zip(axes, ("u_x", "u_y")):
        for table, style in ((turek_hron.REFERENCE_2006, "--"),
                             (turek_hron.REFERENCE_REFINED, ":")):
            if case not in table:
                continue
            values = table[case][name]
            label = "2006" if table is turek_hron.REFERENCE_2006 else "refined"
            if len(values) == 1:
                ax.axhline(values[0], color="k", ls=style, lw=0.8, label=f"{label}: steady")
            else:
                mean, amplitude = values[0], values[1]
                ax.axhline(mean + amplitude, color="k", ls=style, lw=0.8,
                           label=f"{label}: mean +- amplitude")
                ax.axhline(mean - amplitude, color="k", ls=style, lw=0.8)
        ax.set_ylabel(f"{name}(A) [1e-3 m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower left")
    axes[1].set_xlabel("t [s]")
    axes[0].set_title(f"Turek-Hron {case.upper()}: the flag's tip A against the benchmark")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def phases(out, directory, which=None):
    from falling_disk_figures import disk_outline, read, records, triangulation

    solid = records(directory, "solid")
    fluid = dict(records(directory, "fluid"))
    chosen = ([solid[int(i)] for i in which.split(",")] if which else solid[-4:])
    rows = (len(chosen) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(11, 2.1 * rows + 0.6), squeeze=False,
                             layout="constrained")
    for ax, (t, solid_file) in zip(axes.flat, chosen):
        p, c, d = read(directory, fluid[t])
        s_p, s_c, _ = read(directory, solid_file)
        w = d["vorticity"].ravel()
        im = ax.tripcolor(triangulation(p, c), w, shading="gouraud", cmap="RdBu_r",
                          vmin=-80, vmax=80)
        for e in disk_outline(s_p, s_c):
            ax.plot(e[:, 0], e[:, 1], "k-", lw=0.8)
        ax.add_patch(plt.Circle((0.2, 0.2), 0.05, color="0.6"))
        tip_y = s_p[np.argmax(s_p[:, 0]), 1]
        ax.set_xlim(0.1, 1.2)
        ax.set_ylim(0, 0.41)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.4f} s, tip y = {tip_y:.4f}", fontsize=9)
    for ax in axes.flat[len(chosen):]:
        ax.axis("off")
    fig.colorbar(im, ax=axes, shrink=0.9, label="vorticity [1/s] (clipped at +-80)")
    fig.suptitle("The flag and the vorticity")
    fig.savefig(out, dpi=110)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    kind, out = sys.argv[1], sys.argv[2]
    if kind == "tip":
        runs = [a.split("=", 1) for a in sys.argv[4:]]
        tip(out, sys.argv[3], runs)
    elif kind == "phases":
        phases(out, sys.argv[3], sys.argv[4] if len(sys.argv) > 4 else None)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
