#!/usr/bin/python3
"""The stability map of the IFEM coupling (doc/stability.md): short runs of
prm/stability_cavity.prm (a disk in a lid-driven cavity) over the solid's Young's modulus E,
its density ratio rho_s / rho, the time step and the solid's refinement (the fluid/solid node
spacing ratio), for the explicit and the semi-implicit coupling.

Each row (E, rho_s, solid refinement, fluid cells per side) runs for a fixed simulated time,
T = 2000 times the explicit bound the start-up report predicts for that row, and at least
40 steps. A run is stable when the program exits normally (no element inverted, no point
left the fluid, no NaN: those stop the run with exit status 2), every tracked point's speed
stays below 2 (the lid's speed is 1: the flow never reaches 2) and the disk's area changes
by less than 1 %. The runs set IFEM/Allow unstable time step, since they probe where the
start-up guard would refuse.

The fluid's time scheme is backward Euler unless --fluid-time-scheme=bdf2: with BDF2 the
explicit coupling lets undamped elastic modes grow slowly at every dt (doc/stability.md),
so what such a study measures depends on T.

Explicit coupling: the time step is doubled (or halved) from the predicted bound until the
outcome changes, and the bracket is then halved twice in log scale, so the measured bound
lies between the largest stable and the smallest unstable dt, a factor 2^(1/4) apart.
Semi-implicit coupling: the time steps 10, 100, 1000 and 10000 times the predicted explicit
bound, the first one above dt = 1e-2 replaced by 1e-2 (where the flow's own CFL number reaches
0.3) and the ladder ending there.

Writes OUT/runs.csv (every run), OUT/bounds.csv and OUT/bounds.md (measured against
predicted per row), OUT/stability_map.png; prints the table and the wall time.

Usage: stability_map.py [--ifem=build/ifem] [--out=output/stability_map] [--jobs=2]
                        [--quick] [--moduli=1e3,1e5,...] [--ratios=1.001,1.1,...]
                        [--refinements=2,3,4] [--fluids=8,16,32]
                        [--rows=E:ratio:refinement:fluid;...] [--schemes=explicit,semi-implicit]
                        [--fluid-time-scheme=backward euler|bdf2]
                        [--extra="Coupling/Dilation=3;..."]  (entries set in every run)
                        [--ladder=1,0.5,...]  (explicit: these multiples of the prediction
                                               instead of the bracketing)
       (/usr/bin/python3, matplotlib)
"""
import concurrent.futures
import csv
import math
import os
import re
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(ROOT, "prm", "stability_cavity.prm")

MODULI = [1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9]
RATIOS = [1.001, 1.1, 3, 10, 100]
REFINEMENTS = [2, 3, 4]  # fluid/solid node spacing about 1.1, 2.2, 4.5 (fluid 16 x 16)
FLUIDS = [8, 16, 32]  # fluid cells per side
FLUID_TIME_SCHEME = ["backward euler"]  # set from --fluid-time-scheme
EXTRA = []  # more entries for every run, from --extra
LADDER = []  # explicit time steps as multiples of the prediction, from --ladder
SEMI_FACTORS = [10, 100, 1000, 10000]
MAX_SPEED = 2.0
MAX_AREA_CHANGE = 1e-2
STEPS_PER_BOUND = 2000
MIN_STEPS = 40


def options():
    opts = {"ifem": os.path.join(ROOT, "build", "ifem"), "out": "output/stability_map",
            "jobs": "2", "quick": False, "moduli": None, "ratios": None,
            "refinements": None, "fluids": None, "schemes": "explicit,semi-implicit",
            "fluid_time_scheme": "backward euler", "rows": None, "extra": None,
            "ladder": None}
    for a in sys.argv[1:]:
        if a in ("-h", "--help"):
            sys.exit(__doc__)
        if a == "--quick":
            opts["quick"] = True
            continue
        m = re.match(r"--([\w-]+)=(.*)", a)
        name = m.group(1).replace("-", "_") if m else None
        if name not in opts:
            sys.exit("unknown option " + a + "\n" + __doc__)
        opts[name] = m.group(2)
    return opts


def run(ifem, directory, E, rho_s, refinement, fluid, scheme, dt, end_time):
    """One run; returns (stable, reason, steps, wall, predicted bound)."""
    os.makedirs(directory, exist_ok=True)
    args = [ifem, SCENE,
            "--set", "Fluid grid/Arguments=%d, %d : 0, 0 : 1, 1 : true" % (fluid, fluid),
            "--set", "Fluid/Time scheme=" + FLUID_TIME_SCHEME[0],
            "--set", "Solid material/Young's modulus=%g" % E,
            "--set", "Solid material/Density=%g" % rho_s,
            "--set", "Solid grid/Initial global refinements=%d" % refinement,
            "--set", "IFEM/Coupling scheme=" + scheme,
            "--set", "Time/Time step=%.6g" % dt,
            "--set", "Time/End time=%.6g" % end_time,
            "--set", "Output/Interval=0",
            "--set", "Output/Progress interval=1000000",
            "--set", "Output/Directory=" + directory,
            # the study runs where the start-up estimate would refuse to
            "--set", "IFEM/Allow unstable time step=true"]
    for entry in EXTRA:
        args += ["--set", entry]
    start = time.time()
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - start
    with open(os.path.join(directory, "log.txt"), "w") as f:
        f.write(p.stdout)
    m = (re.search(r"explicit-coupling bound: dt < ([0-9.eE+-]+)", p.stdout) or
         re.search(r"sqrt\(rho_s/M\) = ([0-9.eE+-]+)", p.stdout))
    predicted = float(m.group(1)) if m else float("nan")
    m = re.search(r"max rho_e / rho = ([0-9.eE+-]+)", p.stdout)
    excess = float(m.group(1)) if m else float("nan")
    if p.returncode == 1:
        raise RuntimeError("input error in " + directory + ":\n" + p.stdout[-2000:])
    steps = 0
    reason = ""
    try:
        with open(os.path.join(directory, "solid_quantities.csv")) as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = [[float(v) for v in r] for r in reader]
        steps = len(rows) - 1
        area = header.index("area")
        speeds = [i for i, h in enumerate(header) if h.startswith("vx(")]
        a0 = rows[0][area]
        for r in rows:
            if any(not math.isfinite(v) for v in r):
                reason = "not finite"
                break
            if abs(r[area] - a0) > MAX_AREA_CHANGE * abs(a0):
                reason = "area changed by more than 1 %% at t = %g" % r[0]
                break
            if max(math.hypot(r[i], r[i + 1]) for i in speeds) > MAX_SPEED:
                reason = "a tracked point's speed exceeded %g at t = %g" % (MAX_SPEED, r[0])
                break
    except (OSError, StopIteration, ValueError) as e:
        reason = "no quantities (%s)" % e
    if p.returncode != 0:
        stop = [l for l in p.stdout.splitlines() if "run stopped" in l or "ifem:" in l]
        reason = (stop[-1].strip() if stop else "exit status %d" % p.returncode)
    return (reason == "", reason, steps, wall, predicted, excess)


def predicted_bound(ifem, out, E, rho_s, refinement, fluid):
    """The start-up report's bound for the row (a run of one tiny step)."""
    d = os.path.join(out, "predict_E%g_r%g_l%d_f%d" % (E, rho_s, refinement, fluid))
    return run(ifem, d, E, rho_s, refinement, fluid, "explicit", 1e-12, 1e-12)[4:6]


def study_row(ifem, out, E, rho_s, refinement, fluid, schemes, record):
    pred, excess = predicted_bound(ifem, out, E, rho_s, refinement, fluid)
    end_time = STEPS_PER_BOUND * pred
    result = {"E": E, "rho_s": rho_s, "refinement": refinement, "fluid": fluid,
              "predicted": pred, "excess_density": excess}

    def probe(scheme, dt):
        d = os.path.join(out, "E%g_r%g_l%d_f%d_%s_dt%.4g" % (E, rho_s, refinement, fluid,
                                                             scheme, dt))
        t_end = max(end_time, MIN_STEPS * dt)
        stable, reason, steps, wall, _, _ = run(ifem, d, E, rho_s, refinement, fluid, scheme,
                                             dt, t_end)
        record({"E": E, "rho_s": rho_s, "refinement": refinement, "fluid": fluid,
                "fluid_scheme": FLUID_TIME_SCHEME[0], "scheme": scheme,
                "dt": dt, "dt/predicted": dt / pred, "end_time": t_end, "steps": steps,
                "stable": int(stable), "reason": reason, "wall_s": "%.2f" % wall})
        return stable

    if "explicit" in schemes and LADDER:
        outcomes = [(f * pred, probe("explicit", f * pred)) for f in LADDER]
        result["stable_dt"] = max([dt for dt, s in outcomes if s], default=None)
        result["unstable_dt"] = min([dt for dt, s in outcomes if not s], default=None)
    elif "explicit" in schemes:
        dt = pred
        stable = probe("explicit", dt)
        lo, hi = (dt, None) if stable else (None, dt)
        for _ in range(12):  # bracket: factor 2 steps, at most 2^12 either way
            if lo is not None and hi is not None:
                break
            dt = dt * 2 if stable else dt / 2
            stable = probe("explicit", dt)
            if stable:
                lo = dt if lo is None else max(lo, dt)
            else:
                hi = dt if hi is None else min(hi, dt)
        if lo is not None and hi is not None:
            for _ in range(2):
                mid = math.sqrt(lo * hi)
                if probe("explicit", mid):
                    lo = mid
                else:
                    hi = mid
        result["stable_dt"] = lo
        result["unstable_dt"] = hi
    if "semi-implicit" in schemes:
        worst = None
        best = None
        last = 0
        for f in SEMI_FACTORS:
            dt = min(f * pred, 1e-2)
            if dt <= last:
                break
            last = dt
            if probe("semi-implicit", dt):
                best = dt
            elif worst is None:
                worst = dt
        result["semi_stable_up_to"] = best
        result["semi_first_unstable"] = worst
    return result


def figure(path, runs, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ratios = sorted({r["rho_s"] for r in results})
    # the rows shown: solid refinement 3 and fluid 16 x 16 when the map has them (the main
    # part), otherwise the first row's spacings (a map of other rows, e.g. the smoke test's)
    spacing = (3, 16) if any((r["refinement"], r["fluid"]) == (3, 16) for r in results) \
        else (results[0]["refinement"], results[0]["fluid"])
    fig, axes = plt.subplots(len(ratios), 2, figsize=(10, 2.6 * len(ratios)), sharex=True,
                             sharey=True, squeeze=False)
    for i, ratio in enumerate(ratios):
        for j, scheme in enumerate(["explicit", "semi-implicit"]):
            ax = axes[i][j]
            for r in runs:
                if r["rho_s"] != ratio or r["scheme"] != scheme or r["fluid"] != spacing[1]:
                    continue
                marker = "o" if r["stable"] else "x"
                color = "tab:green" if r["stable"] else "tab:red"
                size = 10 + 8 * (r["refinement"] - 2)
                ax.scatter(r["E"], r["dt"], marker=marker, c=color, s=size)
            pred = sorted((r["E"], r["predicted"]) for r in results
                          if r["rho_s"] == ratio and (r["refinement"], r["fluid"]) == spacing)
            ax.plot([p[0] for p in pred], [p[1] for p in pred], "k--", lw=1,
                    label="predicted explicit bound")
            if ax.has_data():
                ax.set_xscale("log")
                ax.set_yscale("log")
            excess = [r["excess_density"] for r in results
                      if r["rho_s"] == ratio and (r["refinement"], r["fluid"]) == spacing]
            ax.set_title("%s, rho_s/rho = %g%s" % (
                scheme, ratio, " (rho_e/rho = %.3g)" % excess[0] if excess else ""), fontsize=9)
            if i == len(ratios) - 1:
                ax.set_xlabel("E")
            if j == 0:
                ax.set_ylabel("dt")
            if i == 0 and j == 0:
                ax.legend(fontsize=7)
    fig.suptitle("IFEM stability map (prm/stability_cavity.prm, fluid %d x %d, %s): "
                 "o stable, x unstable; marker size: solid refinement"
                 % (spacing[1], spacing[1], FLUID_TIME_SCHEME[0]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    opts = options()
    ifem = os.path.abspath(opts["ifem"])
    out = os.path.abspath(opts["out"])
    os.makedirs(out, exist_ok=True)
    moduli = [float(v) for v in opts["moduli"].split(",")] if opts["moduli"] else MODULI
    ratios = [float(v) for v in opts["ratios"].split(",")] if opts["ratios"] else RATIOS
    schemes = opts["schemes"].split(",")
    FLUID_TIME_SCHEME[0] = opts["fluid_time_scheme"]
    if opts["extra"]:
        EXTRA.extend(opts["extra"].split(";"))
    if opts["ladder"]:
        LADDER.extend(float(v) for v in opts["ladder"].split(","))
    if opts["rows"]:
        # E:rho_s/rho:solid refinement:fluid cells per side, separated by ';'
        rows = [(float(e), float(r), int(l), int(n))
                for e, r, l, n in (row.split(":") for row in opts["rows"].split(";"))]
    else:
        refinements = ([int(v) for v in opts["refinements"].split(",")]
                       if opts["refinements"] else REFINEMENTS)
        fluids = [int(v) for v in opts["fluids"].split(",")] if opts["fluids"] else FLUIDS
        rows = []
        for n in fluids:
            for l in refinements:
                for E in moduli:
                    for ratio in ratios:
                        # the spacings vary only around the middle of the grid unless asked for
                        if ((l, n) != (3, 16) and not (opts["refinements"] or opts["fluids"])
                                and (E not in (1e5, 1e7) or ratio != 1.1)):
                            continue
                        rows.append((E, ratio, l, n))
    if opts["quick"]:
        rows = [r for r in rows if r[0] in (1e4, 1e7) and r[1] in (1.1, 10) and r[2:] == (3, 16)]
    start = time.time()
    runs = []
    keys = ["E", "rho_s", "refinement", "fluid", "fluid_scheme", "scheme", "dt", "dt/predicted", "end_time", "steps",
            "stable", "reason", "wall_s"]
    # every run as it finishes (a study stopped half-way keeps what it measured)
    partial = open(os.path.join(out, "runs_partial.csv"), "w", newline="")
    partial_writer = csv.DictWriter(partial, fieldnames=keys)
    partial_writer.writeheader()

    lock = threading.Lock()

    def record(r):
        with lock:
            runs.append(r)
            partial_writer.writerow(r)
            partial.flush()

    with concurrent.futures.ThreadPoolExecutor(max_workers=int(opts["jobs"])) as pool:
        futures = [pool.submit(study_row, ifem, out, E, ratio, l, n, schemes, record)
                   for (E, ratio, l, n) in rows]
        results = [f.result() for f in futures]
    wall = time.time() - start
    partial.close()
    runs.sort(key=lambda r: (r["fluid"], r["refinement"], r["E"], r["rho_s"], r["scheme"], r["dt"]))
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in runs:
            w.writerow(r)

    def fmt(v):
        return "-" if v is None else "%.3g" % v

    lines = ["| E | rho_s/rho | solid refinement | fluid cells | rho_e/rho | predicted | explicit: stable dt | "
             "explicit: unstable dt | measured / predicted | semi-implicit: stable up to | "
             "semi-implicit: unstable at |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    with open(os.path.join(out, "bounds.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["E", "rho_s", "refinement", "fluid", "excess_density", "predicted",
                    "stable_dt", "unstable_dt", "measured_over_predicted", "semi_stable_up_to",
                    "semi_first_unstable"])
        for r in sorted(results, key=lambda r: (r["fluid"], r["refinement"], r["E"],
                                                r["rho_s"])):
            lo, hi = r.get("stable_dt"), r.get("unstable_dt")
            ratio = math.sqrt(lo * hi) / r["predicted"] if lo and hi else None
            w.writerow([r["E"], r["rho_s"], r["refinement"], r["fluid"], r["excess_density"],
                        r["predicted"], lo, hi, ratio,
                        r.get("semi_stable_up_to"), r.get("semi_first_unstable")])
            lines.append("| %g | %g | %d | %d | %s | %s | %s | %s | %s | %s | %s |" % (
                r["E"], r["rho_s"], r["refinement"], r["fluid"], fmt(r["excess_density"]),
                fmt(r["predicted"]), fmt(lo), fmt(hi),
                fmt(ratio), fmt(r.get("semi_stable_up_to")), fmt(r.get("semi_first_unstable"))))
    with open(os.path.join(out, "bounds.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    figure(os.path.join(out, "stability_map.png"), runs, results)
    print("%d runs in %.0f s wall time (%s jobs); %s" % (len(runs), wall, opts["jobs"],
                                                          os.path.join(out, "stability_map.png")))


if __name__ == "__main__":
    main()
