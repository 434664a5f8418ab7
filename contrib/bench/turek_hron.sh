#!/usr/bin/env bash
# Turek-Hron FSI: runs prm/turek_hron_CASE.prm (CASE = fsi1, fsi2, fsi3) and prints
# turek_hron.py's comparison with the benchmark; the last line is
#   CASE u_y(A) error E % , drag error E % , wall W s
# (for FSI2/FSI3 the amplitudes' errors). --coarse: a smoke run, the fluid one level
# coarser around the flag and to t = 0.5 only (FSI2/FSI3: t = 0.1; its errors say nothing
# about the method).
# Extra arguments are passed to ifem (e.g. --set "Mesh adaptation/Levels=3"). OUT: the
# run's directory (default output/turek_hron_CASE); WITHIN_DRAG=P: also say whether the
# drag is within P % of the benchmark (exit status 1 if not).
# Usage: contrib/bench/turek_hron.sh CASE [--coarse] [ifem arguments ...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ifem="${IFEM:-$here/build/ifem}"
case="${1:?usage: turek_hron.sh fsi1|fsi2|fsi3 [--coarse] [ifem arguments]}"
shift
scene="$here/prm/turek_hron_$case.prm"
[ -f "$scene" ] || { echo "turek_hron.sh: no scene $scene" >&2; exit 1; }
extra=()
if [ "${1:-}" = "--coarse" ]; then
  shift
  if grep -q "^subsection Mesh adaptation" "$scene"; then
    extra=(--set "Mesh adaptation/Levels=1" --set "Time/End time=0.5")
  else
    # a scene refined by Fluid grid/Local refinement: its first refinement only
    first=$(sed -n 's/^ *set Local refinement *= *\([^|]*\).*/\1/p' "$scene" | sed 's/ *$//')
    extra=(--set "Fluid grid/Local refinement=$first" --set "Time/End time=0.1")
  fi
fi
out="${OUT:-output/turek_hron_$case}"
mkdir -p "$(dirname "$out")"
start=$(date +%s.%N)
"$ifem" "$scene" --no-timing --set "Output/Directory=$out" --set "Output/Interval=0" \
  "${extra[@]}" "$@" > "$out.log"
end=$(date +%s.%N)
within=()
[ -n "${WITHIN_DRAG:-}" ] && within=(--within-drag "$WITHIN_DRAG")
python3 "$here/contrib/bench/turek_hron.py" "$case" "$out" \
  --wall "$(python3 -c "print($end - $start)")" "${within[@]}"
