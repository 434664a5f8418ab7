#!/usr/bin/python3
"""Leaflet tip displacement and velocity against time (the paper's Figs. 13 and 14) from the
solid_quantities.csv of leaflet runs (the tracked point 0 is the tip).

Usage: leaflet_figures.py OUT.png LABEL=CSV [LABEL=CSV ...]   (matplotlib; /usr/bin/python3)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for arg in sys.argv[2:]:
        label, path = arg.rsplit("=", 1)
        with open(path) as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = [[float(v) for v in r] for r in reader]
        v = header.index("vx(0)")  # the tip's x, y, vx, vy are the columns v-2 ... v+1
        t = [r[0] for r in rows]
        x0, y0 = rows[0][v - 2], rows[0][v - 1]
        series = {
            "tip displacement u_x [cm]": [r[v - 2] - x0 for r in rows],
            "tip displacement u_y [cm]": [r[v - 1] - y0 for r in rows],
            "tip velocity v_x [cm/s]": [r[v] for r in rows],
            "tip velocity v_y [cm/s]": [r[v + 1] for r in rows],
        }
        for ax, (name, values) in zip(axes.flat, series.items()):
            ax.plot(t, values, label=label)
            ax.set_ylabel(name)
            ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Leaflet tip (cf. the paper's Figs. 13-14), explicit coupling, dt = 2e-6")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=110)


if __name__ == "__main__":
    main()
