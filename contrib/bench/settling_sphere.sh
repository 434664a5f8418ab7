#!/usr/bin/env bash
# The settling sphere (prm/settling_sphere_stokes.prm) against Haberman and Sayre's
# wall-corrected Stokes velocity: runs the scene and prints settling_sphere.py's comparison;
# the last line is
#   sphere lambda L, U_ref R, U E (extrapolated), error E % , wall W s
# --coarse: Mesh adaptation/Levels = 1 and the solid once coarser (the scene's sequence,
# below; about 35 s, its error -3.7 %: doc/three_d.md).
# LEVELS="l1 l2" (two values of Mesh adaptation/Levels, one apart): the two runs side by
# side (one per core), each with the solid refined l - 1 times (the fluid/solid spacing of
# the scene at every level), each extrapolated in time, then the two in the mesh size
# (Richardson, first order), U = 2 U_fine - U_coarse; the last line is then
#   sphere Richardson 2 U_fine - U_coarse: U_ref R, U E, error E % , wall W s
# (W the wall time of the pair). On this scene the error is not first order (levels 2 and 3
# differ by 0.15 %, doc/three_d.md): the finer run's line is the figure to read.
# Extra arguments are passed to ifem. OUT: the runs' directory (default
# output/settling_sphere); WITHIN=P: exit status 1 unless the (last) error is within P %.
# Usage: contrib/bench/settling_sphere.sh [--coarse] [ifem arguments ...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ifem="${IFEM:-$here/build/ifem}"
scene="$here/prm/settling_sphere_stokes.prm"
analysis="$here/contrib/bench/settling_sphere.py"
out="${OUT:-output/settling_sphere}"
extra=()
if [ "${1:-}" = "--coarse" ]; then
  shift
  extra=(--set "Mesh adaptation/Levels=1" --set "Solid grid/Initial global refinements=0")
fi
mkdir -p "$out"
within=()
[ -n "${WITHIN:-}" ] && within=(--within "$WITHIN")
now() { date +%s.%N; }
run() { # directory, then ifem arguments
  local dir="$1"
  shift
  "$ifem" "$scene" --no-timing --set "Output/Directory=$dir" --set "Output/Interval=0" \
    "${extra[@]}" "$@" > "$dir.log"
}
start=$(now)
if [ -z "${LEVELS:-}" ]; then
  run "$out/run" "$@"
  wall=$(python3 -c "print(f'{$(now) - $start:.0f}')")
  python3 "$analysis" "$out/run" --wall "$wall" "${within[@]}"
  exit
fi
read -r coarse fine <<< "$LEVELS"
[ "$fine" = "$((coarse + 1))" ] || { echo "LEVELS: two levels one apart" >&2; exit 2; }
run_level() { # a level, then ifem arguments: the solid refined one time less
  local l="$1"
  shift
  run "$out/level$l" --set "Mesh adaptation/Levels=$l" \
    --set "Solid grid/Initial global refinements=$((l - 1))" "$@"
}
run_level "$coarse" "$@" &
first=$!
run_level "$fine" "$@"
wait $first
wall=$(python3 -c "print(f'{$(now) - $start:.0f}')")
python3 "$analysis" "$out/level$coarse"
python3 "$analysis" "$out/level$fine"
python3 "$analysis" "$out/level$fine" --richardson "$out/level$coarse" \
  --wall "$wall" "${within[@]}"
