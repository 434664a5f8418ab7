#!/usr/bin/env python3
"""The explicit coupling's sign-flip eigenvalue against measured outcomes.

For each case below (a scene, its overrides, and the outcome measured with the guard
overridden: stable or unstable), runs ifem for no time step, reads the start-up report's
sign-flip eigenvalue lambda (SignFlipEigenvalue, include/ifem/ifem/sign_flip_eigenvalue.h)
and the spread excess density max rho_e / rho, and prints whether lambda < 1 predicts the
outcome. The last line counts the cases the estimate sorts right.

Where the outcomes come from (each case says which):
  map      doc/results/stability_runs.csv: the stability map's cavity disk (backward Euler,
           E = 1e5), rows (rho_s/rho, solid refinement, fluid cells per side); the estimate
           at the row's largest stable time step, or for a row where every time step tried
           was unstable at the smallest one
  bdf2map  doc/stability.md section 3: the first map's BDF2 density sweeps (runs of 2000
           times the old estimate)
  leaflet  doc/stability.md section 3: prm/leaflet.prm with the explicit coupling, backward
           Euler in the fluid, dt half the elastic bound (from bound)
  ifem.md  doc/ifem.md, the Stokes falling disk's table (runs to t = 0.15 or 0.09)
  issue22  the FE-kernel falling disk at mu = 2 (an element inverts within 20 steps at
           dt = 1e-4 and 2e-4); at mu = 10 (doc/ifem.md: stable to t = 0.15) it is weakly
           unstable in a run to t = 0.5 (the ifem.md case marked so)
  default  prm/default.prm (the paper's disk), which runs to its end
  bracket  (with --brackets) the map's elastic bound: each row whose runs were stable at some
           time steps and unstable at others, at the largest stable and the smallest
           unstable time step above it

Usage: sign_flip_check.py [--ifem build/ifem] [--only SUBSTRING] [--jobs 2] [--brackets]
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def prm(name):
    return os.path.join(ROOT, "prm", name)


def cavity(ratio, refinement, fluid, scheme="backward euler", dt=1e-5):
    return (prm("stability_cavity.prm"),
            {"Solid material/Density": ratio,
             "Solid grid/Initial global refinements": refinement,
             "Fluid grid/Arguments": f"{fluid}, {fluid} : 0, 0 : 1, 1 : true",
             "Fluid/Time scheme": scheme, "Solid material/Young's modulus": "1e5",
             "Time/Time step": dt})


BAND1 = "(abs(x-1) < 0.6) * (abs(y-2.65) < 0.7)"
BAND2 = BAND1 + " | (abs(x-1) < 0.5) * (abs(y-2.65) < 0.6)"


def map_time_step(ratio, refinement, fluid, stable):
    """The time step of the map's row (E = 1e5, backward Euler, explicit) that tests the
    estimate hardest: the largest stable one of a stable row, the smallest of an unstable
    row (every one the map tried was unstable)."""
    path = os.path.join(ROOT, "doc", "results", "stability_runs.csv")
    steps = [float(r["dt"]) for r in csv.DictReader(open(path))
             if r["scheme"] == "explicit" and r["fluid_scheme"] == "backward euler"
             and float(r["E"]) == 1e5 and float(r["rho_s"]) == ratio
             and int(r["refinement"]) == refinement and int(r["fluid"]) == fluid
             and int(r["stable"]) == stable and r["part"] in ("main", "excess_be")]
    return (max(steps) if stable else min(steps)) if steps else 1e-5


def cases():
    out = []
    # the stability map, backward Euler, E = 1e5
    measured = {(1.5, 2, 16): 1, (1.5, 3, 8): 1, (1.5, 3, 16): 1, (1.5, 3, 32): 1,
                (1.5, 4, 16): 1, (2.0, 2, 16): 1, (2.0, 3, 8): 1, (2.0, 3, 16): 1,
                (2.0, 3, 32): 0, (2.0, 4, 16): 1, (2.25, 2, 16): 0, (2.25, 3, 8): 1,
                (2.25, 3, 16): 0, (2.25, 3, 32): 0, (2.25, 4, 16): 0, (2.5, 2, 16): 0,
                (2.5, 3, 8): 0, (2.5, 3, 16): 0, (2.5, 3, 32): 0, (2.5, 4, 16): 0,
                (3.0, 3, 16): 0, (1.1, 3, 16): 1}
    for (ratio, refinement, fluid), stable in measured.items():
        dt = map_time_step(ratio, refinement, fluid, stable)
        scene, sets = cavity(ratio, refinement, fluid, dt=f"{dt:.4g}")
        out.append((f"cavity BE rho_s {ratio} ref {refinement} fluid {fluid} dt {dt:.3g}", "map",
                    scene, sets, stable))
    for (ratio, refinement), stable in {(3.0, 3): 1, (2.5, 2): 1, (2.5, 4): 1, (3.25, 2): 0,
                                        (3.25, 3): 0, (3.25, 4): 0}.items():
        scene, sets = cavity(ratio, refinement, 16, "bdf2")
        out.append((f"cavity BDF2 rho_s {ratio} ref {refinement} fluid 16", "bdf2map",
                    scene, sets, stable))
    for dilation, stable in {2: 0, 3: 0, 4: 0, 5: 1}.items():
        out.append((f"leaflet BE explicit dilation {dilation}", "leaflet", prm("leaflet.prm"),
                    {"IFEM/Coupling scheme": "explicit", "Coupling/Dilation": dilation,
                     "Fluid/Time scheme": "backward euler",
                     "IFEM/Time step choice": "from bound"}, stable))
    stokes = prm("falling_disk_stokes_uniform.prm")
    for label, sets, stable in [
            ("Stokes disk L0 rkpm", {}, 1),
            # issue 5 ran it stably to t = 0.15; run to t = 0.5 its x velocity grows from
            # round-off (2e-16 at t = 0.15) to 9e-4, by 0.8 % per step: weakly unstable
            ("Stokes disk L0 fe (run to t = 0.5)", {"Coupling/Kernel": "fe"}, 0),
            ("Stokes disk L0 peskin", {"Coupling/Kernel": "peskin",
                                       "Fluid grid/Arguments": "40, 100 : 0, 0 : 2, 5 : true"}, 1),
            ("Stokes disk L0 rkpm Q2 disk", {"Solid/Degree": 2,
                                             "Solid grid/Initial global refinements": 2}, 1),
            ("Stokes disk L0 fe Q2 disk", {"Coupling/Kernel": "fe", "Solid/Degree": 2,
                                           "Solid grid/Initial global refinements": 2}, 0),
            ("Stokes disk L0 rkpm a=1.25", {"Coupling/Dilation": 1.25}, 0),
            ("Stokes disk L1 fe", {"Coupling/Kernel": "fe",
                                   "Fluid grid/Initial global refinements": 1,
                                   "Solid grid/Initial global refinements": 4}, 1),
            ("Stokes disk local-1 fe dt 2e-4", {"Coupling/Kernel": "fe",
                                                "Fluid grid/Local refinement": BAND1,
                                                "Solid grid/Initial global refinements": 4,
                                                "Time/Time step": 2e-4}, 1),
            ("Stokes disk local-2 fe dt 2e-4", {"Coupling/Kernel": "fe",
                                                "Fluid grid/Local refinement": BAND2,
                                                "Solid grid/Initial global refinements": 5,
                                                "Time/Time step": 2e-4}, 1),
            ("Stokes disk local-2 fe solid ref 4", {"Coupling/Kernel": "fe",
                                                    "Fluid grid/Local refinement": BAND2,
                                                    "Solid grid/Initial global refinements": 4}, 1),
            ("Stokes disk local-2 fe solid ref 3", {"Coupling/Kernel": "fe",
                                                    "Fluid grid/Local refinement": BAND2,
                                                    "Solid grid/Initial global refinements": 3}, 0)]:
        out.append((label, "ifem.md", stokes, sets, stable))
    for mu, dt, stable in [(2, 1e-4, 0), (2, 2e-4, 0)]:
        out.append((f"Stokes disk L0 fe mu {mu} dt {dt}", "issue22", stokes,
                    {"Coupling/Kernel": "fe", "Fluid/Viscosity": mu, "Time/Time step": dt},
                    stable))
    out.append(("default scene (falling disk, mu 1)", "default", prm("default.prm"), {}, 1))
    return out


def bracket_cases():
    """The elastic bound: every row of the map (backward Euler, explicit) whose runs were
    stable at some time steps and unstable at others, at the largest stable time step and
    at the smallest unstable one above it."""
    path = os.path.join(ROOT, "doc", "results", "stability_runs.csv")
    extra = {"dilation3": {"Coupling/Dilation": 3}, "dilation4": {"Coupling/Dilation": 4},
             "nu045": {"Solid material/Poisson's ratio": 0.45}}
    rows = {}
    for r in csv.DictReader(open(path)):
        if r["scheme"] != "explicit" or r["fluid_scheme"] != "backward euler":
            continue
        key = (r["part"] if r["part"] in extra else "", float(r["E"]), float(r["rho_s"]),
               int(r["refinement"]), int(r["fluid"]))
        rows.setdefault(key, []).append((float(r["dt"]), int(r["stable"])))
    out = []
    for (part, E, ratio, refinement, fluid), runs in sorted(rows.items()):
        stable = [dt for dt, s in runs if s]
        if not stable or all(s for _, s in runs):
            continue
        largest = max(stable)
        above = [dt for dt, s in runs if not s and dt > largest]
        if not above:
            continue
        for dt, outcome in ((largest, 1), (min(above), 0)):
            scene, sets = cavity(ratio, refinement, fluid, dt=f"{dt:.4g}")
            sets["Solid material/Young's modulus"] = f"{E:g}"
            sets.update(extra.get(part, {}))
            out.append((f"cavity {part or 'BE'} E {E:g} rho_s {ratio} ref {refinement} "
                        f"fluid {fluid} dt {dt:.3g}", "bracket", scene, sets, outcome))
    return out


def run(ifem, case):
    label, source, scene, sets, stable = case
    with tempfile.TemporaryDirectory() as work:
        args = [ifem, scene, "--no-timing"]
        sets = dict(sets)
        for key, value in sets.items():
            if value is not None:
                args += ["--set", f"{key}={value}"]
        # one step: the report is all that is needed
        args += ["--set", "IFEM/Allow unstable time step=true", "--set", "Output/Interval=0",
                 "--set", "Output/Progress interval=0", "--set", f"Output/Directory={work}",
                 "--set", "Time/End time=0"]
        text = subprocess.run(args, capture_output=True, text=True).stdout
    lam = re.search(r"sign-flip eigenvalue: lambda = ([0-9.e+-]+)", text)
    rho_e = re.search(r"max rho_e / rho = ([0-9.e+-]+)", text)
    if not (lam and rho_e):
        return label, source, stable, None, None, text[-300:]
    return label, source, stable, float(rho_e.group(1)), float(lam.group(1)), ""


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ifem", default=os.environ.get("IFEM", os.path.join(ROOT, "build", "ifem")))
    p.add_argument("--only", default="")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--brackets", action="store_true",
                   help="also the elastic bound's brackets of the map (about 100 runs)")
    a = p.parse_args()
    selected = [c for c in cases() + (bracket_cases() if a.brackets else [])
                if a.only in c[0]]
    print(f"{'case':50s} {'source':8s} {'measured':9s} {'rho_e/rho':>9s} {'lambda':>8s}  guard")
    right = 0
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for label, source, stable, rho_e, lam, error in pool.map(lambda c: run(a.ifem, c),
                                                                   selected):
            if lam is None:
                print(f"{label:50s} {source:8s} no report line: {error}")
                continue
            agrees = (lam < 1) == bool(stable)
            right += agrees
            print(f"{label:50s} {source:8s} {'stable' if stable else 'unstable':9s} "
                  f"{rho_e:9.3g} {lam:8.4g}  {'right' if agrees else 'WRONG'}")
    print(f"sign-flip eigenvalue: {right} of {len(selected)} cases sorted right by lambda < 1")


if __name__ == "__main__":
    main()
