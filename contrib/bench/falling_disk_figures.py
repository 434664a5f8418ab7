#!/usr/bin/python3
"""Pictures of falling-disk runs: the paper's Figs. 8, 9 and 10, and the error-against-run-
time plot of falling_disk_study.sh.

Needs matplotlib, and for fields and stresses VTK's Python module (`bash contrib/install-dependencies.sh --plots`; run with
/usr/bin/python3).

  falling_disk_figures.py fields RUN_DIR OUT.png [RECORDS]   # Fig. 8: |v| and the disk
  falling_disk_figures.py stresses RUN_DIR OUT.png [RECORDS] # Fig. 9: sigma_xx, yy, xy
  falling_disk_figures.py velocity OUT.png MU LABEL=CSV ...  # Fig. 10: v(t) against Eq. 24
  falling_disk_figures.py study OUT.png STUDY.txt ...        # |error| against wall time

RUN_DIR is an output directory of an ifem falling-disk run (fluid.pvd, solid.pvd);
RECORDS a comma-separated list of record numbers (default: three spread over the run).
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import falling_disk_reference as reference  # noqa: E402


def eq24(mu):
    return reference.eq24(mu=mu)


def records(run_dir, name):
    text = open(f"{run_dir}/{name}.pvd").read()
    return [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)".*?file="([^"]+)"', text)]


def read(run_dir, filename):
    import vtk  # only the field pictures need VTK's Python module
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(f"{run_dir}/{filename}")
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())[:, :2]
    cells = vtk_to_numpy(grid.GetCells().GetData()).reshape(-1, 5)[:, 1:]
    data = {grid.GetPointData().GetArrayName(i): vtk_to_numpy(grid.GetPointData().GetArray(i))
            for i in range(grid.GetPointData().GetNumberOfArrays())}
    return points, cells, data


def triangulation(points, cells):
    triangles = np.vstack([cells[:, [0, 1, 2]], cells[:, [0, 2, 3]]])
    return mtri.Triangulation(points[:, 0], points[:, 1], triangles)


def pick(run_dir, arg):
    recs = records(run_dir, "solid")
    if arg:
        return [recs[int(i)] for i in arg.split(",")]
    n = len(recs)
    return [recs[i] for i in sorted({1, n // 2, n - 1})]


def disk_outline(points, cells):
    # boundary edges: edges of one cell only (the VTU repeats shared vertices per cell, so
    # vertices are identified by their rounded coordinates)
    keys = [tuple(np.round(x, 9)) for x in points]
    count = {}
    for c in cells:
        for a, b in zip(c, np.roll(c, -1)):
            ka, kb = keys[a], keys[b]
            key = (ka, kb) if ka < kb else (kb, ka)
            count[key] = count.get(key, 0) + 1
    return [np.array([a, b]) for (a, b), k in count.items() if k == 1]


def fields(run_dir, out, which=None):
    chosen = pick(run_dir, which)
    fluid = dict(records(run_dir, "fluid"))
    fig, axes = plt.subplots(1, len(chosen), figsize=(4 * len(chosen), 5.5))
    for ax, (t, solid_file) in zip(np.atleast_1d(axes), chosen):
        p, c, d = read(run_dir, fluid[t])
        s_p, s_c, s_d = read(run_dir, solid_file)
        centre = s_p.mean(axis=0)
        speed = np.linalg.norm(d["velocity"][:, :2], axis=1)
        tri = triangulation(p, c)
        im = ax.tripcolor(tri, speed, shading="gouraud", cmap="viridis")
        window = (np.abs(p[:, 0] - centre[0]) < 1.0) & (np.abs(p[:, 1] - centre[1]) < 0.8)
        idx = np.where(window)[0][::11]
        ax.quiver(p[idx, 0], p[idx, 1], d["velocity"][idx, 0], d["velocity"][idx, 1],
                  color="w", scale=18 * max(speed.max(), 1e-12), width=0.004)
        for e in disk_outline(s_p, s_c):
            ax.plot(e[:, 0], e[:, 1], "r-", lw=1.5)
        ax.set_xlim(0, 2)
        ax.set_ylim(centre[1] - 0.8, centre[1] + 0.8)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g} s")
        fig.colorbar(im, ax=ax, shrink=0.7, label="|v| [cm/s]")
    fig.suptitle("Fluid velocity and the deformed disk (cf. the paper's Fig. 8)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def stresses(run_dir, out, which=None):
    chosen = pick(run_dir, which)
    names = ["sigma_xx", "sigma_yy", "sigma_xy"]
    fig, axes = plt.subplots(len(chosen), 3, figsize=(10, 3.2 * len(chosen)), squeeze=False)
    for row, (t, solid_file) in enumerate(chosen):
        p, c, d = read(run_dir, solid_file)
        tri = triangulation(p, c)
        for col, name in enumerate(names):
            ax = axes[row][col]
            values = d[name]
            m = np.abs(values).max()
            im = ax.tripcolor(tri, values, shading="gouraud", cmap="RdBu_r", vmin=-m, vmax=m)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{name}, t = {t:g} s", fontsize=9)
            fig.colorbar(im, ax=ax, shrink=0.8)
    fig.suptitle("Cauchy stress in the disk [dyn/cm^2] (cf. the paper's Fig. 9)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def velocity(out, mu, runs):
    ref = eq24(mu)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for label, path in runs:
        with open(path) as f:
            rows = list(csv.DictReader(f))
        t = [float(r["time"]) for r in rows]
        v = [-float(r["centroid_vy"]) for r in rows]
        ax.plot(t, v, label=label)
    ax.axhline(ref, color="k", ls="--", label=f"Eq. 24: {ref:.4g} cm/s")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("downward centroid velocity [cm/s]")
    ax.set_title(f"Falling disk, mu = {mu:g} (cf. the paper's Fig. 10)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def study(out, files):
    """|error| against wall time, one point per row of the study tables: the marker is the
    kernel, the colour the mesh and the coupling points (uniform or locally refined meshes,
    the adapted meshes of Mesh adaptation with the nodes or Gauss points), a star the
    Richardson extrapolations of two runs."""
    fig, ax = plt.subplots(figsize=(10, 5.5))
    markers = {"rkpm": "o", "fe": "s", "peskin": "^"}
    colours = {"uniform or local, nodes": "C0", "adaptive, nodes": "C1",
               "adaptive, Gauss points": "C2", "Richardson of two runs": "C3"}
    for path in files:
        for line in open(path).read().splitlines()[1:]:
            m = re.match(r"(.*?)\s+(\d+|-)\s+(\d+|-)\s+(\S+)\s+([-+\d.]+)%\s+([\d.]+)s", line)
            if not m:
                continue
            label, wall, err = m.group(1).strip(), float(m.group(6)), abs(float(m.group(5)))
            kernel = ("fe" if " fe" in label or "(FE)" in label else
                      "peskin" if "peskin" in label else "rkpm")
            if "Richardson" in label:
                kind = "Richardson of two runs"
            elif re.match(r"A\d", label):
                kind = "adaptive, Gauss points" if "quad" in label else "adaptive, nodes"
            else:
                kind = "uniform or local, nodes"
            ax.loglog(wall, err, "*" if kind.startswith("Richardson") else markers[kernel],
                      color=colours[kind], ms=12 if kind.startswith("Richardson") else 6)
            ax.annotate(label, (wall, err), textcoords="offset points", xytext=(4, 2),
                        fontsize=5.5)
    for kernel, marker in markers.items():
        ax.plot([], [], marker, color="0.4", label=kernel)
    for kind, colour in colours.items():
        ax.plot([], [], "*" if kind.startswith("Richardson") else "o", color=colour,
                label=kind)
    ax.axhline(1.0, color="k", ls=":", label="goals: 1 % (one run), 0.2 % (Richardson)")
    ax.axhline(0.2, color="k", ls=":")
    ax.axvline(60, color="k", ls="--", lw=0.8, label="goal: 60 s")
    ax.set_xlabel("wall time [s] (one core; Richardson: both runs side by side on 2 cores)")
    ax.set_ylabel("|terminal velocity error| vs Eq. 24 [%]")
    ax.set_title("Stokes falling disk: error against run time")
    ax.set_xlim(10, 1000)
    ax.set_ylim(0.03, 40)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    kind = sys.argv[1]
    if kind == "fields":
        fields(sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) > 4 else None)
    elif kind == "stresses":
        stresses(sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) > 4 else None)
    elif kind == "velocity":
        runs = [a.rsplit("=", 1) for a in sys.argv[4:]]
        velocity(sys.argv[2], float(sys.argv[3]), runs)
    elif kind == "study":
        study(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
