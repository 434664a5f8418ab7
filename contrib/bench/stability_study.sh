#!/bin/bash
# The stability study of doc/stability.md: contrib/bench/stability_map.py over
#   main       the grid of E (1e3 ... 1e9) and rho_s/rho (1.001 ... 100), both couplings, and
#              the fluid/solid spacings (solid refinement 2, 3, 4; fluid 8, 16, 32 cells per
#              side) around E = 1e5, 1e7, rho_s/rho = 1.1; backward Euler in the fluid
#   dilation3, dilation4, nu045
#              the explicit bound with a wider kernel and with nu = 0.45 (E = 1e5, 1e7)
#   excess_be  the excess-density threshold, backward Euler: rho_s/rho = 1.5 ... 2.5 over
#              the spacings
#   bdf2       the explicit coupling with BDF2 in the fluid: E = 1e5, 1e7 at 1, 1/2, ...,
#              1/32 times the predicted bound (how many steps until the run fails)
#   smoke      one explicit run at the predicted bound (E = 1e5, rho_s/rho = 1.1, solid
#              refinement 2, fluid 8 x 8): that the study runs (the bench smoke test)
# Each part writes OUT/<part>/{runs.csv,bounds.csv,bounds.md,stability_map.png} and prints
# its table and wall time.
#
# Usage: IFEM=build/ifem [OUT=output/stability_study] [JOBS=2] contrib/bench/stability_study.sh [PART...]
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/stability_study}
JOBS=${JOBS:-2}
map() {
  local part=$1
  shift
  echo "== $part"
  /usr/bin/python3 "$here/stability_map.py" --ifem="$IFEM" --out="$OUT/$part" --jobs="$JOBS" "$@"
}
elastic_rows="1e5:1.1:3:16;1e7:1.1:3:16"
spacings() { # rows E:ratio over the spacings
  local rows=""
  for ratio in "$@"; do
    for ln in 2:16 3:16 4:16 3:8 3:32; do
      rows="$rows;1e5:$ratio:$ln"
    done
  done
  echo "${rows#;}"
}
parts=${*:-main dilation3 dilation4 nu045 excess_be bdf2}
for part in $parts; do
  case $part in
    main) map main ;;
    dilation3) map dilation3 --schemes=explicit --rows="$elastic_rows" --extra="Coupling/Dilation=3" ;;
    dilation4) map dilation4 --schemes=explicit --rows="$elastic_rows" --extra="Coupling/Dilation=4" ;;
    nu045) map nu045 --schemes=explicit --rows="$elastic_rows" --extra="Solid material/Poisson's ratio=0.45" ;;
    excess_be) map excess_be --schemes=explicit --rows="$(spacings 1.5 2 2.25 2.5)" ;;
    bdf2) map bdf2 --schemes=explicit --fluid-time-scheme=bdf2 --rows="$elastic_rows" \
            --ladder=1,0.5,0.25,0.125,0.0625,0.03125 ;;
    smoke) map smoke --schemes=explicit --rows="1e5:1.1:2:8" --ladder=1 ;;
    *) echo "unknown part $part" >&2; exit 1 ;;
  esac
done
