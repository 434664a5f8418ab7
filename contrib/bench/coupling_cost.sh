#!/usr/bin/env bash
# Cost of the coupling operator (contrib/bench/coupling_cost.cc) on one core, for each kernel:
# 1e3, 1e4, 1e5 particles on a fixed fluid mesh (64 x 64 Q2/Q1 cells), and 1e4 particles on
# three fluid meshes (32^2, 64^2, 128^2 cells). Columns: fluid DoFs, particles, nonzeros of
# Phi, wall seconds for the set-up (node table and candidate lists, once per fluid mesh),
# the first insertion (global search + weights), one move (re-sort + weights: what a time
# step pays to rebuild Phi) and one interpolate + spread.
# Usage: contrib/bench/coupling_cost.sh [kernels (default "rkpm peskin fe")]
#          [particle counts on the 64 x 64 mesh (default "1000 10000 100000")]
#          [mesh levels for 1e4 particles (default "5 7"; "" for none)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bench="${BENCH:-$here/build/bench_coupling_cost}"
kernels="${1:-rkpm peskin fe}"
counts="${2-1000 10000 100000}"
levels="${3-5 7}"
printf "%7s %7s %8s %9s %9s %9s %9s %9s\n" kernel DoFs points nonzeros setup insert move apply
for kernel in $kernels; do
  for n in $counts; do "$bench" "$kernel" 6 "$n"; done
  for level in $levels; do "$bench" "$kernel" "$level" 10000; done
done
