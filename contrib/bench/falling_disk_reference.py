#!/usr/bin/env python3
"""The reference terminal velocities of the falling disk, in one place.

Every script of contrib/bench that compares a falling-disk run with theory takes its
numbers from here (import it, or run it: it prints them for a shell script).

- Eq. 24 of the IFEM paper (Clift et al. 1978): a rigid cylinder of radius r midway between
  two walls L apart from its centre, in creeping flow,
      u_t = (rho_s - rho) g r^2 / (4 mu) (ln(L/r) - 0.9157 + 1.7244 (r/L)^2 - 1.7302 (r/L)^4).
- The exact Stokes value: a body-fitted Stokes computation of the drag on the same
  cylinder gives K = F / (mu U) = 21.967, where Eq. 24 implies 4 pi / 0.571611 = 21.984 at
  r/L = 1/4; the exact drag is lower, so the exact terminal velocity is higher,
  EXACT_OVER_EQ24 = 21.984 / 21.967 = 1.00077 times Eq. 24 (1.75369 cm/s at mu = 10;
  ../shared/reference/benchmarks.md, section 1, which also quotes a body-fitted steady
  Navier-Stokes solve at Re 0.088: 1.753645). The factor is the one for r/L = 1/4 only.

Usage: falling_disk_reference.py [--mu 10] [--rho-s 3] [--rho 1] [--g 981] [--r 0.25] [--L 1]
prints "eq24 <value>" and "exact <value>".
"""
import argparse
import math

# the body-fitted drag's correction to Eq. 24 at r / L = 1/4 (benchmarks.md, section 1)
EXACT_OVER_EQ24 = 1.00077


def eq24(rho_s=3.0, rho=1.0, g=981.0, r=0.25, mu=10.0, L=1.0):
    """Eq. 24: the terminal velocity of a cylinder between two walls in creeping flow."""
    k = r / L
    bracket = math.log(L / r) - 0.9157 + 1.7244 * k**2 - 1.7302 * k**4
    return (rho_s - rho) * g * r**2 / (4 * mu) * bracket


def exact_stokes(rho_s=3.0, rho=1.0, g=981.0, r=0.25, mu=10.0, L=1.0):
    """The exact Stokes terminal velocity (body-fitted drag); valid for r / L = 1/4 only."""
    if abs(r / L - 0.25) > 1e-12:
        raise ValueError("the exact Stokes correction is known for r / L = 1/4 only")
    return EXACT_OVER_EQ24 * eq24(rho_s, rho, g, r, mu, L)


def add_arguments(parser):
    """The disk's and the fluid's parameters as command-line options (defaults: the
    verification scene prm/falling_disk_stokes.prm)."""
    parser.add_argument("--mu", type=float, default=10.0)
    parser.add_argument("--rho-s", type=float, default=3.0)
    parser.add_argument("--rho", type=float, default=1.0)
    parser.add_argument("--g", type=float, default=981.0)
    parser.add_argument("--r", type=float, default=0.25)
    parser.add_argument("--L", type=float, default=1.0, help="half the channel width")


def arguments_of(a):
    return dict(rho_s=a.rho_s, rho=a.rho, g=a.g, r=a.r, mu=a.mu, L=a.L)


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(p)
    a = p.parse_args()
    print(f"eq24 {eq24(**arguments_of(a)):.6g}")
    if abs(a.r / a.L - 0.25) < 1e-12:
        print(f"exact {exact_stokes(**arguments_of(a)):.6g}")
