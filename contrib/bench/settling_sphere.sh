#!/usr/bin/env bash
# The settling sphere (prm/settling_sphere_stokes.prm) against Haberman and Sayre's
# wall-corrected Stokes velocity: runs the scene and prints settling_sphere.py's comparison;
# the last line is
#   sphere lambda L, U_ref R, U E (extrapolated), error E % , wall W s
# LEVELS="l1 l2" (two values of Mesh adaptation/Levels, one apart): the two runs side by
# side (one per core), each extrapolated in time, then in the mesh size (Richardson, first
# order: the interface error halves per level, doc/ifem.md), U = 2 U_fine - U_coarse; the
# last line is then
#   sphere Richardson levels l1, l2: U_ref R, U E, error E % , wall W s
# (W the wall time of the pair). --coarse: Mesh adaptation/Levels = 1 (about 45 s; its
# error is the coarse mesh's, -29 %: doc/three_d.md).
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
  extra=(--set "Mesh adaptation/Levels=1")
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
run "$out/level$coarse" --set "Mesh adaptation/Levels=$coarse" "$@" &
first=$!
run "$out/level$fine" --set "Mesh adaptation/Levels=$fine" "$@"
wait $first
wall=$(python3 -c "print(f'{$(now) - $start:.0f}')")
python3 "$analysis" "$out/level$coarse"
python3 "$analysis" "$out/level$fine"
python3 "$analysis" "$out/level$fine" --richardson "$out/level$coarse" \
  --wall "$wall" "${within[@]}"
