#!/usr/bin/python3
"""Leaflet tip displacement and velocity against time (the paper's Figs. 13 and 14) from the
solid_quantities.csv of leaflet runs (the tracked point 0 is the tip), and for each run the
amplitudes over its second half (the second of two periods): max |u| - the displacement's
magnitude -, and max |v|, printed as a table (for the trends against Re and St).

Usage: leaflet_figures.py [--title=TEXT] OUT.png LABEL=CSV[@TAU] [LABEL=CSV[@TAU] ...]
       (matplotlib; /usr/bin/python3). With @TAU (the run's period) given for every run,
       time is plotted as t / tau, so that scenes of different periods overlay.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    args = sys.argv[1:]
    title = "Leaflet tip (cf. the paper's Figs. 13-14), explicit coupling, dt = 2e-6"
    if args and args[0].startswith("--title="):
        title = args.pop(0)[len("--title="):]
    if len(args) < 2:
        sys.exit(__doc__)
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    print("%-24s %12s %12s %12s %12s" % ("run", "t_end", "max |u|", "max |v|", "u_x range"))
    periods = [a.rsplit("@", 1)[1] if "@" in a.rsplit("=", 1)[1] else None for a in args[1:]]
    scaled = all(p is not None for p in periods)
    for arg in args[1:]:
        label, path = arg.rsplit("=", 1)
        tau = 1.0
        if "@" in path:
            path, period = path.rsplit("@", 1)
            tau = float(period) if scaled else 1.0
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
        half = [i for i, ti in enumerate(t) if ti >= t[-1] / 2]
        ux, uy = series["tip displacement u_x [cm]"], series["tip displacement u_y [cm]"]
        vx, vy = series["tip velocity v_x [cm/s]"], series["tip velocity v_y [cm/s]"]
        print("%-24s %12.4g %12.4g %12.4g %12.4g" % (
            label, t[-1],
            max((ux[i] ** 2 + uy[i] ** 2) ** 0.5 for i in half),
            max((vx[i] ** 2 + vy[i] ** 2) ** 0.5 for i in half),
            max(ux[i] for i in half) - min(ux[i] for i in half)))
        for ax, (name, values) in zip(axes.flat, series.items()):
            ax.plot([ti / tau for ti in t], values, label=label)
            ax.set_ylabel(name)
            ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t / tau" if scaled else "t [s]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(args[0], dpi=110)


if __name__ == "__main__":
    main()
