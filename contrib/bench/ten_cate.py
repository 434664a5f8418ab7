#!/usr/bin/env python3
"""A sphere settling from rest in ten Cate et al.'s box (prm/ten_cate_e1.prm), from an IFEM
run's output directory: its velocity against the Basset-Boussinesq-Oseen equation of an
unbounded Stokes flow (valid while the walls are far compared with the viscous length and
the Reynolds number is small: the first tens of milliseconds), and the plateau against
u_inf.

Usage: ten_cate.py OUTPUT_DIRECTORY [--u-inf U] [--plot FILE [--also DIRECTORY ...]]
       ten_cate.py --check

The equation (a sphere of radius a, density rho_s, from rest under its excess weight F):
    (m + m_a) dv/dt = F - 6 pi mu a v - 6 a^2 sqrt(pi rho mu) int_0^t v'(s) / sqrt(t - s) ds,
m = rho_s V, m_a = rho V / 2, F = (rho_s - rho) V g. It is integrated with piecewise
constant accelerations, the history integral exact for them (backward Euler in the drag
and the added mass). --check verifies the integrator: without the history term against
the exponential v = U (1 - exp(-t / tau)); with it, against the early-time expansion
v = a0 t (1 - (4/3) c sqrt(t) + O(t)), a0 = F / (m + m_a), c = 6 a^2 sqrt(pi rho mu) /
(m + m_a); and the step's convergence.

The scene's numbers come from the run's parameters_used.prm (Fluid/Density, Viscosity,
Solid material/Density, Solid/Gravity, the sphere's radius from Solid grid/Arguments).
The script prints the run's vertical velocity at four early times against the equation,
the largest settling speed, when it is reached, and its ratio to u_inf (0.038 m/s for E1,
benchmarks.md section 7; --u-inf for E2-E4); its last line is
    ten Cate: v_max V m/s at t T s (V / u_inf = R), early times E1 ... E4 % from BBO
--plot FILE draws v(t) with the equation's early curve (matplotlib), and with --also
the v(t) of other runs (e.g. other levels) beside it.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from settling_sphere import numbers, read_parameters  # noqa: E402


def bbo_velocity(rho_s, rho, mu, a, g, t_end, n, history=True):
    """v(t_k), k = 0 ... n, of the equation above on n equal steps to t_end."""
    volume = 4.0 / 3.0 * math.pi * a**3
    inertia = (rho_s + 0.5 * rho) * volume
    force = (rho_s - rho) * volume * g
    drag = 6 * math.pi * mu * a
    basset = 6 * a * a * math.sqrt(math.pi * rho * mu) if history else 0.0
    h = t_end / n
    v, acceleration = [0.0], []
    for k in range(1, n + 1):
        t = k * h
        # the history of the earlier intervals: a_j int 1/sqrt(t - s) ds over each
        past = sum(acceleration[j - 1] * 2 * (math.sqrt(t - (j - 1) * h) - math.sqrt(t - j * h))
                   for j in range(1, k))
        w = 2 * math.sqrt(h)  # the new interval's weight
        lhs = inertia / h + drag + basset * w / h
        rhs = force + (inertia + basset * w) * v[-1] / h - basset * past
        v.append(rhs / lhs)
        acceleration.append((v[-1] - v[-2]) / h)
    return v


def check():
    """The integrator against exact solutions; returns True when all agree."""
    rho_s, rho, mu, a, g = 1120.0, 970.0, 0.373, 0.0075, 9.81
    volume = 4.0 / 3.0 * math.pi * a**3
    inertia = (rho_s + 0.5 * rho) * volume
    u = (rho_s - rho) * volume * g / (6 * math.pi * mu * a)
    tau = inertia / (6 * math.pi * mu * a)
    ok = True
    # without the history term: backward Euler, first order; 4000 steps over 2 tau
    t_end, n = 2 * tau, 4000
    v = bbo_velocity(rho_s, rho, mu, a, g, t_end, n, history=False)
    exact = u * (1 - math.exp(-2))
    error = abs(v[-1] - exact) / exact
    print(f"no history: v(2 tau) = {v[-1]:.6e}, exact {exact:.6e}, relative error {error:.1e}")
    ok &= error < 1e-3
    # with it, early times: at first dv/dt = a0, the history integral 2 a0 sqrt(t), so
    # dv/dt = a0 (1 - 2 c sqrt(t)) + O(t) and v = a0 t (1 - (4/3) c sqrt(t) + O(t)); at
    # t = 1e-6 the history term is 5.3e-3 of v, the next ones about c^2 t = 2e-5
    a0 = (rho_s - rho) * volume * g / inertia
    c_b = 6 * a * a * math.sqrt(math.pi * rho * mu) / inertia
    t_end = 1e-6
    v = bbo_velocity(rho_s, rho, mu, a, g, t_end, 4000)
    expansion = a0 * t_end * (1 - 4.0 / 3.0 * c_b * math.sqrt(t_end))
    error = abs(v[-1] - expansion) / expansion
    term = 4.0 / 3.0 * c_b * math.sqrt(t_end)
    print(f"history, t = 1e-6: v = {v[-1]:.6e}, expansion {expansion:.6e}, "
          f"relative difference {error:.1e} (the history term {term:.1e}, the next "
          f"ones about {c_b**2 * t_end:.0e})")
    ok &= error < 5 * c_b**2 * t_end + 5e-4
    # convergence in the step (first order): from 1000 to 2000 steps v(0.025) changes by
    # less than 3e-4 (the 4000 steps the comparison uses: half of that again)
    coarse = bbo_velocity(rho_s, rho, mu, a, g, 0.025, 1000)[-1]
    fine = bbo_velocity(rho_s, rho, mu, a, g, 0.025, 2000)[-1]
    change = abs(fine - coarse) / fine
    print(f"v(0.025) with 1000 and 2000 steps: {coarse:.6e}, {fine:.6e} ({change:.1e})")
    ok &= change < 3e-4
    print("check:", "yes" if ok else "no")
    return ok


def settling_speed(directory):
    """The times and the downward centroid velocities of a run's solid_quantities.csv."""
    times, speeds = [], []
    with open(os.path.join(directory, "solid_quantities.csv")) as f:
        for row in csv.DictReader(f):
            times.append(float(row["time"]))
            speeds.append(-float(row["centroid_vz"]))
    return times, speeds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("directory", nargs="?")
    parser.add_argument("--u-inf", type=float, default=0.038)
    parser.add_argument("--plot")
    parser.add_argument("--also", nargs="*", default=[])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    if args.check:
        sys.exit(0 if check() else 1)
    if not args.directory:
        parser.error("an output directory (or --check)")

    values = read_parameters(os.path.join(args.directory, "parameters_used.prm"))
    rho = float(values["Fluid/Density"])
    mu = float(values["Fluid/Viscosity"])
    rho_s = float(values["Solid material/Density"])
    g = math.sqrt(sum(x * x for x in numbers(values["Solid/Gravity"])))
    a = numbers(values["Solid grid/Arguments"].split(":")[1])[0]

    times, speeds = settling_speed(args.directory)
    if len(times) < 2:
        sys.exit("ten_cate.py: no steps in solid_quantities.csv")
    dt = times[1] - times[0]

    early = [t for t in (0.00625, 0.0125, 0.01875, 0.025) if t <= times[-1] + 1e-12]
    n = 4000
    reference = bbo_velocity(rho_s, rho, mu, a, g, early[-1], n)
    errors = []
    print(f"sphere a = {a}, rho_s = {rho_s}, rho = {rho}, mu = {mu}, g = {g}, dt = {dt}")
    for t in early:
        k = min(range(len(times)), key=lambda i: abs(times[i] - t))
        bbo = reference[round(t / early[-1] * n)]
        errors.append(100 * (speeds[k] - bbo) / bbo)
        print(f"  t = {t:.5f}: v = {speeds[k]:.5e}, BBO (unbounded Stokes) {bbo:.5e}, "
              f"{errors[-1]:+.1f} %")
    k = max(range(len(speeds)), key=lambda i: speeds[i])
    print(f"  largest settling speed {speeds[k]:.5e} m/s at t = {times[k]:.4f} s "
          f"(run to t = {times[-1]:.4f} s); u_inf = {args.u_inf}")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(times, speeds, label=os.path.basename(os.path.normpath(args.directory)))
        for other in args.also:
            ax.plot(*settling_speed(other), label=os.path.basename(os.path.normpath(other)))
        curve_t = [early[-1] * i / n for i in range(n + 1)]
        ax.plot(curve_t, reference, "--", label="BBO, unbounded Stokes")
        ax.axhline(args.u_inf, color="grey", lw=0.8, label="u_inf (unbounded)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("settling speed [m/s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    print(f"ten Cate: v_max {speeds[k]:.4e} m/s at t {times[k]:.3f} s "
          f"(V / u_inf = {speeds[k] / args.u_inf:.3f}), early times "
          + " ".join(f"{e:+.1f}" for e in errors) + " % from BBO")


if __name__ == "__main__":
    main()
