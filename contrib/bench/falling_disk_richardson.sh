#!/bin/bash
# The Stokes falling disk (falling_disk_stokes.prm, Eq. 24: 1.75234 cm/s) to 0.5 % in
# under a minute on 2 cores: two IFEM runs with the FE kernel on fluid meshes refined
# locally around the disk's path once and twice (solid refined with them, so that the
# fluid/solid spacing ratio stays ~1.6), run side by side on the two cores, to t = 0.09
# with dt = 2e-4. Each run's terminal velocity is extrapolated in time (Aitken, samples
# t = 0.03, 0.06, 0.09); then the two are extrapolated in the mesh size (Richardson,
# first order, which the uniform refinements of doc/ifem.md show: the error halves per
# level), v = 2 v_fine - v_coarse.
#
# Usage: contrib/bench/falling_disk_richardson.sh   (IFEM=build/ifem, OUT=output/richardson)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/richardson}
mkdir -p "$OUT"
band1="(abs(x-1) < 0.6) * (abs(y-2.65) < 0.7)"
band2="$band1 | (abs(x-1) < 0.5) * (abs(y-2.65) < 0.6)"
common=(--set "Coupling/Kernel=fe" --set "Time/Time step=2e-4" --set "Time/End time=0.09"
        --set "Output/Interval=0" --set "Output/Progress interval=0")
start=$(date +%s.%N)
"$IFEM" "$root/prm/falling_disk_stokes.prm" "${common[@]}" \
  --set "Fluid grid/Local refinement=$band1" --set "Solid grid/Initial global refinements=4" \
  --set "Output/Directory=$OUT/level1" > "$OUT/level1.log" 2>&1 &
first=$!
"$IFEM" "$root/prm/falling_disk_stokes.prm" "${common[@]}" \
  --set "Fluid grid/Local refinement=$band2" --set "Solid grid/Initial global refinements=5" \
  --set "Output/Directory=$OUT/level2" > "$OUT/level2.log" 2>&1
wait $first
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
terminal() {
  python3 "$here/falling_disk_terminal.py" "$1/solid_quantities.csv" --t0 0.03 |
    sed -n 's/.*extrapolated \([0-9.e+-]*\);.*/\1/p'
}
v1=$(terminal "$OUT/level1")
v2=$(terminal "$OUT/level2")
python3 - "$v1" "$v2" "$wall" <<'PY'
import math, sys
v1, v2, wall = map(float, sys.argv[1:])
r, L = 0.25, 1.0
eq24 = 2 * 981 * r**2 / (4 * 10) * (math.log(L / r) - 0.9157 + 1.7244 * (r / L)**2
                                    - 1.7302 * (r / L)**4)
v = 2 * v2 - v1
print(f"level 1: v_t = {v1:.6g}  error {v1 / eq24 - 1:+.3%}")
print(f"level 2: v_t = {v2:.6g}  error {v2 / eq24 - 1:+.3%}")
print(f"Richardson 2 v2 - v1 = {v:.6g}  error {v / eq24 - 1:+.3%} against Eq. 24 ({eq24:.6g});"
      f" {v / (eq24 / 1.00077) - 1:+.3%} against the exact Stokes value (Eq. 24 / 1.00077)")
print(f"wall time (both runs, side by side on 2 cores): {wall:.1f} s")
PY
