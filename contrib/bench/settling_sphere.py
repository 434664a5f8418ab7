#!/usr/bin/env python3
"""Terminal velocity of a sphere settling on the axis of a circular cylinder, from an IFEM
run's output directory, against Haberman and Sayre's wall-corrected Stokes velocity.

Usage: settling_sphere.py OUTPUT_DIRECTORY [--t0 T] [--richardson COARSE_DIRECTORY]
                          [--wall W] [--within P]
       settling_sphere.py --table

The reference (Haberman and Sayre 1958, as quoted in ../shared/reference/benchmarks.md,
section 7): a rigid sphere of radius a on the axis of a cylinder of diameter D, in creeping
flow, lambda = 2 a / D,
    U / U_inf = (1 - 2.1050 l + 2.0865 l^3 - 1.7068 l^5 + 0.72603 l^6) / (1 - 0.75857 l^5),
    U_inf = 2 (rho_s - rho) g a^2 / (9 mu)   (Stokes, unbounded).
The formula matches the exact values to 3 decimals up to lambda = 0.3: the script refuses
lambda > 0.3.

The scene's numbers are read from the run's parameters_used.prm: Fluid/Density and
Viscosity, Solid material/Density, Solid/Gravity (along the cylinder's axis, x), the
cylinder's radius from Fluid grid/Arguments (cylinder: radius : half length;
subdivided_cylinder: subdivisions : radius : half length) and the sphere's radius from
Solid grid/Arguments (hyper_ball: centre : radius : ...). A Vertex transformation in
either grid is refused.

The centroid velocity approaches its terminal value about exponentially (the flow across
the cylinder develops on the viscous time (D/2)^2 rho / (5.78 mu), the first zero of J_0
squared; a soft sphere on coarse levels adds a slower tail, doc/three_d.md). The script takes the samples of solid_quantities.csv with t >= t0 (default:
half the run) whose centre is at least two diameters D from both ends, and extrapolates
v(t) = v_inf + A q^t by Aitken's delta-squared rule on three equally spaced samples (the
last one and two earlier ones; refused unless the ratio of their differences is at most
0.8). It prints the samples, the last and the extrapolated velocity, the reference and the
relative errors; its last line is
    sphere lambda L, U_ref R, U E (extrapolated), error E % [, wall W s]
--richardson COARSE_DIRECTORY: a run one Mesh adaptation level coarser; the two terminal
velocities are extrapolated in the mesh size assuming first order (the interface error
halving per level, which the scene's sequence does not show), U = 2 U - U_coarse, and the last line is
    sphere Richardson 2 U_fine - U_coarse: U_ref R, U E, error E % [, wall W s]
With --within P, one more line says whether the (last) error is within P % (yes/no), and
the exit status is 1 unless it is. --table: the formula against the exact values.
"""
import argparse
import csv
import os
import sys


# the exact U / U_inf (Haberman and Sayre's Table, as quoted in benchmarks.md, section 7)
EXACT = {0.1: 0.792, 0.2: 0.595, 0.3: 0.422, 0.4: 0.278, 0.5: 0.168, 0.6: 0.090}


def haberman_sayre(lam):
    """U / U_inf of a sphere on the axis of a cylinder, lambda = sphere / cylinder diameter."""
    numerator = 1 - 2.1050 * lam + 2.0865 * lam**3 - 1.7068 * lam**5 + 0.72603 * lam**6
    return numerator / (1 - 0.75857 * lam**5)


def stokes_velocity(rho_s, rho, g, a, mu):
    """U_inf: the Stokes settling velocity of a sphere of radius a in an unbounded fluid."""
    return 2 * (rho_s - rho) * g * a**2 / (9 * mu)


def read_parameters(path):
    """The entries of a deal.II parameter file, keyed by 'Section/Entry'."""
    values, sections = {}, []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("subsection "):
                sections.append(line[len("subsection "):].strip())
            elif line == "end":
                sections.pop()
            elif line.startswith("set "):
                key, _, value = line[4:].partition("=")
                values["/".join(sections + [key.strip()])] = value.strip()
    return values


def numbers(text):
    return [float(x) for x in text.replace(",", " ").split()]


def scene_of(values):
    """The sphere's and the cylinder's numbers from a run's parameters."""
    for grid in ("Fluid grid", "Solid grid"):
        if values.get(grid + "/Vertex transformation", ""):
            sys.exit(f"{grid}/Vertex transformation is set: the radii cannot be read")
    generator = values["Fluid grid/Generator"]
    fields = values["Fluid grid/Arguments"].split(":")
    if generator == "cylinder":
        R, half_length = float(fields[0]), float(fields[1])
    elif generator == "subdivided_cylinder":
        R, half_length = float(fields[1]), float(fields[2])
    else:
        sys.exit(f"Fluid grid/Generator = {generator}: not a cylinder")
    if values["Solid grid/Generator"] != "hyper_ball":
        sys.exit("Solid grid/Generator: not hyper_ball")
    a = float(values["Solid grid/Arguments"].split(":")[1])
    gravity = numbers(values["Solid/Gravity"])
    if len(gravity) != 3 or abs(gravity[1]) + abs(gravity[2]) > 0 or gravity[0] >= 0:
        sys.exit("Solid/Gravity: expected (-g, 0, 0), along the cylinder's axis")
    return dict(R=R, half_length=half_length, a=a, g=-gravity[0],
                rho=float(values["Fluid/Density"]), mu=float(values["Fluid/Viscosity"]),
                rho_s=float(values["Solid material/Density"]))


def terminal_velocity(directory, t0=None):
    """The scene's numbers, the reference, and the Aitken extrapolation of a run's centroid
    velocity: a dict."""
    s = scene_of(read_parameters(os.path.join(directory, "parameters_used.prm")))
    lam = s["a"] / s["R"]
    if lam > 0.3:
        sys.exit(f"lambda = {lam:g} > 0.3: Haberman and Sayre's formula is not accurate there")
    s["lambda"] = lam
    s["reference"] = haberman_sayre(lam) * stokes_velocity(s["rho_s"], s["rho"], s["g"],
                                                           s["a"], s["mu"])
    with open(os.path.join(directory, "solid_quantities.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    t0 = t0 if t0 is not None else 0.5 * rows[-1]["time"]
    reach = s["half_length"] - 4 * s["R"]
    window = [r for r in rows if r["time"] >= t0 - 1e-12 and abs(r["centroid_x"]) <= reach]
    if len(window) < 3:
        sys.exit(f"{directory}: fewer than three samples with t >= {t0:g} and |x| <= {reach:g}")
    last = window[-1]
    t_mid = 0.5 * (window[0]["time"] + last["time"])
    mid = min(window, key=lambda r: abs(r["time"] - t_mid))
    first = min(window, key=lambda r: abs(r["time"] - (2 * mid["time"] - last["time"])))
    v0, v1, v2 = (-r["centroid_vx"] for r in (first, mid, last))
    # Aitken's rule needs a geometric approach, q = (v2 - v1) / (v1 - v0) in (0, 1); the
    # correction it adds to v2 is (v2 - v1) q / (1 - q): q <= 0.8 keeps it within 4 times
    # the last difference
    q = (v2 - v1) / (v1 - v0) if v1 != v0 else 0
    if not 0 <= q <= 0.8:
        sys.exit(f"{directory}: the samples {v0:.6g}, {v1:.6g}, {v2:.6g} (ratio of differences "
                 f"{q:.3g}) are not close enough to a limit for Aitken's rule: run longer")
    s["ratio"] = q
    s["samples"] = [(r["time"], v) for r, v in ((first, v0), (mid, v1), (last, v2))]
    s["last"] = v2
    s["terminal"] = v2 - (v2 - v1) ** 2 / (v2 - 2 * v1 + v0) if v1 != v0 else v2
    return s


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("directory", nargs="?")
    p.add_argument("--t0", type=float, default=None)
    p.add_argument("--richardson", metavar="COARSE_DIRECTORY", default=None,
                   help="a run one mesh adaptation level coarser: extrapolate the two "
                        "(first order), 2 U - U_coarse")
    p.add_argument("--wall", type=float, default=None, help="wall time to print, seconds")
    p.add_argument("--within", type=float, default=None,
                   help="a percentage: say whether the (last) error is within it")
    p.add_argument("--table", action="store_true",
                   help="print the formula at lambda = 0.1 ... 0.6 against the exact values")
    args = p.parse_args()
    if args.table:
        for lam, exact in EXACT.items():
            print(f"lambda {lam:.1f}: formula {haberman_sayre(lam):.4f}, exact {exact:.3f}, "
                  f"difference {haberman_sayre(lam) / exact - 1:+.2%}")
        return
    if args.directory is None:
        p.error("an output directory is needed (or --table)")

    s = terminal_velocity(args.directory, args.t0)
    reference = s["reference"]
    wall = f" , wall {args.wall:.0f} s" if args.wall is not None else ""
    if args.richardson is None:
        (ta, v0), (tb, v1), (tc, v2) = s["samples"]
        print(f"sphere a = {s['a']:g} on the axis of a cylinder R = {s['R']:g}: "
              f"lambda = {s['lambda']:g}, U / U_inf = {haberman_sayre(s['lambda']):.6g}")
        print(f"samples t = {ta:.4g}, {tb:.4g}, {tc:.4g}: v = {v0:.6g}, {v1:.6g}, {v2:.6g} "
              f"(ratio of differences {s['ratio']:.3g})")
        print(f"terminal velocity: last {v2:.6g} ({v2 / reference - 1:+.3%}), extrapolated "
              f"{s['terminal']:.6g}; Haberman-Sayre {reference:.6g}")
        print(f"Re = rho U 2a / mu = {s['rho'] * s['terminal'] * 2 * s['a'] / s['mu']:.3g}")
        error = s["terminal"] / reference - 1
        print(f"sphere lambda {s['lambda']:g}, U_ref {reference:.6g}, U {s['terminal']:.6g} "
              f"(extrapolated), error {100 * error:+.2f} %{wall}")
    else:
        c = terminal_velocity(args.richardson, args.t0)
        for key in ("a", "R", "rho", "rho_s", "mu", "g"):
            if abs(c[key] - s[key]) > 1e-12 * abs(s[key]):
                sys.exit(f"--richardson: the two runs differ in {key}")
        value = 2 * s["terminal"] - c["terminal"]
        error = value / reference - 1
        print(f"errors: coarse {c['terminal'] / reference - 1:+.3%}, fine "
              f"{s['terminal'] / reference - 1:+.3%}, their ratio "
              f"{(c['terminal'] / reference - 1) / (s['terminal'] / reference - 1):.3g} "
              "(2 for first order)")
        print(f"sphere Richardson 2 U_fine - U_coarse: U_ref {reference:.6g}, U {value:.6g}, "
              f"error {100 * error:+.2f} %{wall}")
    if args.within is not None:
        inside = abs(error) <= args.within / 100
        print(f"within {args.within:g} %: {'yes' if inside else 'no'}")
        sys.exit(0 if inside else 1)


if __name__ == "__main__":
    main()
