#!/bin/bash
# The Stokes falling disk (falling_disk_stokes_uniform.prm, Eq. 24: 1.75234 cm/s) to a
# fraction of a percent in under a minute on 2 cores: two IFEM runs whose interface resolution differs by
# one level, run side by side on the two cores, to t = 0.09. Each run's terminal velocity is
# extrapolated in time (Aitken, samples t = 0.03, 0.06, 0.09); then the two are
# extrapolated in the mesh size (Richardson, first order, which the refinements of
# doc/ifem.md show: the error halves per level), v = 2 v_fine - v_coarse.
#
# MODE=local (the default): the FE kernel on fluid meshes refined locally around the disk's
#   whole path once and twice (Fluid grid/Local refinement), dt = 2e-4.
# MODE=adaptive: the paper's RKPM kernel on fluid meshes that follow the disk (Mesh
#   adaptation, 1 and 2 levels), dt = 4e-4.
# Either way the solid is refined with the fluid, so that the fluid/solid spacing ratio stays
# ~1.6. The script also prints the ratio of the two runs' errors (2 for first order).
#
# Usage: contrib/bench/falling_disk_richardson.sh   (IFEM=build/ifem, OUT=output/richardson;
#        MODE=local|adaptive; END_TIME=0.09 and T0=0.03 the run's end and the first Aitken
#        sample; SETS, more --set arguments for both runs, e.g. a coarser scene for a smoke
#        test; WITHIN, a percentage: exit with status 1 unless the extrapolation is within it
#        of the exact Stokes value, as the tests falling_disk_richardson_within and
#        falling_disk_adaptive_within assert)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/richardson}
mkdir -p "$OUT"
END_TIME=${END_TIME:-0.09}
T0=${T0:-0.03}
common=(--set "Time/End time=$END_TIME" --set "Output/Interval=0" --set "Output/Progress interval=0")
case "${MODE:-local}" in
  local)
    band1="(abs(x-1) < 0.6) * (abs(y-2.65) < 0.7)"
    band2="$band1 | (abs(x-1) < 0.5) * (abs(y-2.65) < 0.6)"
    common+=(--set "Coupling/Kernel=fe" --set "Time/Time step=2e-4")
    level1=(--set "Fluid grid/Local refinement=$band1")
    level2=(--set "Fluid grid/Local refinement=$band2") ;;
  adaptive)
    common+=(--set "Coupling/Kernel=rkpm" --set "Time/Time step=4e-4")
    level1=(--set "Mesh adaptation/Levels=1")
    level2=(--set "Mesh adaptation/Levels=2") ;;
  *) echo "MODE must be local or adaptive" >&2; exit 2 ;;
esac
eval "extra=(${SETS:-})"
common+=("${extra[@]}")
start=$(date +%s.%N)
"$IFEM" "$root/prm/falling_disk_stokes_uniform.prm" "${common[@]}" "${level1[@]}" \
  --set "Solid grid/Initial global refinements=4" \
  --set "Output/Directory=$OUT/level1" > "$OUT/level1.log" 2>&1 &
first=$!
"$IFEM" "$root/prm/falling_disk_stokes_uniform.prm" "${common[@]}" "${level2[@]}" \
  --set "Solid grid/Initial global refinements=5" \
  --set "Output/Directory=$OUT/level2" > "$OUT/level2.log" 2>&1
wait $first
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
terminal() {
  python3 "$here/falling_disk_terminal.py" "$1/solid_quantities.csv" --t0 "$T0" |
    sed -n 's/.*extrapolated \([0-9.e+-]*\);.*/\1/p'
}
v1=$(terminal "$OUT/level1")
v2=$(terminal "$OUT/level2")
python3 - "$v1" "$v2" "$wall" "$here" "${WITHIN:-}" <<'PY'
import sys
sys.path.insert(0, sys.argv[4])
within = float(sys.argv[5]) if sys.argv[5] else None
import falling_disk_reference as reference
v1, v2, wall = map(float, sys.argv[1:4])
eq24, exact = reference.eq24(), reference.exact_stokes()
v = 2 * v2 - v1
print(f"level 1: v_t = {v1:.6g}  error {v1 / eq24 - 1:+.3%}")
print(f"level 2: v_t = {v2:.6g}  error {v2 / eq24 - 1:+.3%}")
print(f"ratio of the errors against the exact value: {(v1 / exact - 1) / (v2 / exact - 1):.3f}"
      " (2 for first order)")
print(f"Richardson 2 v2 - v1 = {v:.6g}  error {v / eq24 - 1:+.3%} against Eq. 24 ({eq24:.6g});"
      f" {v / exact - 1:+.3%} against the exact Stokes value ({exact:.6g},"
      f" {reference.EXACT_OVER_EQ24} x Eq. 24)")
print(f"wall time (both runs, side by side on 2 cores): {wall:.1f} s")
if within is not None:
    error = 100 * (v / exact - 1)
    inside = abs(error) <= within
    print(f"within {within} % of the exact Stokes value: {'yes' if inside else 'no'}")
    sys.exit(0 if inside else 1)
PY
