#!/bin/bash
# OpenIFEM's leaflet test (prm/openifem_leaflet.prm, semi-implicit coupling): the tip's
# displacement at t = 1 and the wall time, for the scene as given and refined in time, in
# the fluid mesh and in the solid mesh and degree (the Q1 leaflet locks: kappa / mu = 246),
# so that the change under refinement can be read off. OpenIFEM takes about 380 s for the
# base case on this machine.
#
# Usage: IFEM=build/ifem contrib/bench/openifem_leaflet_study.sh [CASES_FILE]
#
# Each case is one line "label | --set ... --set ...". Rows: label, fluid DoFs, steps, tip
# (corner 0.95, 0.4) displacement u_x, u_y at t = 1, its change against the first case,
# wall time; to stdout and $OUT/study.txt (OUT=output/openifem_leaflet_study).
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/openifem_leaflet_study}
mkdir -p "$OUT"

default_cases() {
  cat <<'CASES'
base (dt 5e-3, fluid 0.05/0.025, solid 8 x 32 Q1) |
dt 2.5e-3 | --set "Time/Time step=2.5e-3"
fluid 0.025/0.0125 | --set "Fluid grid/Initial global refinements=1"
solid 16 x 64 Q1 | --set "Solid grid/Initial global refinements=3"
solid 32 x 128 Q1 | --set "Solid grid/Initial global refinements=4"
solid 8 x 32 Q2 | --set "Solid/Degree=2"
solid 16 x 64 Q2 | --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=3"
solid 32 x 128 Q2 | --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=4"
solid 16 x 64 Q2, dt 2.5e-3 | --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=3" --set "Time/Time step=2.5e-3"
solid 16 x 64 Q2, fluid 0.025/0.0125 | --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=3" --set "Fluid grid/Initial global refinements=1"
CASES
}

cases=$(if [ -n "${1:-}" ]; then cat "$1"; else default_cases; fi)
printf "%-44s %8s %6s %12s %12s %10s %10s %8s\n" case "DoFs" steps "u_x tip" "u_y tip" \
  "d u_x" "d u_y" "wall s" | tee "$OUT/study.txt"
n=0
ref_x=""
ref_y=""
while IFS= read -r line; do
  [ -z "$line" ] && continue
  label=$(echo "${line%%|*}" | sed 's/ *$//')
  args=${line#*|}
  dir="$OUT/case$n"
  n=$((n + 1))
  start=$(date +%s.%N)
  eval "\"$IFEM\" \"$root/prm/openifem_leaflet.prm\" --set \"Output/Directory=$dir\" \
    --set \"Output/Interval=0\" $args" > "$dir.log" 2>&1
  end=$(date +%s.%N)
  dofs=$(sed -n 's/^Fluid: .*cells, \([0-9]*\) DoFs.*/\1/p' "$dir.log")
  steps=$(($(wc -l < "$dir/solid_quantities.csv") - 2))
  read -r ux uy <<< "$(tail -1 "$dir/solid_quantities.csv" |
    awk -F, '{printf "%.6e %.6e", $7 - 0.95, $8 - 0.4}')"
  if [ -z "$ref_x" ]; then ref_x=$ux; ref_y=$uy; fi
  read -r dx dy <<< "$(awk -v a="$ux" -v b="$ref_x" -v c="$uy" -v d="$ref_y" \
    'BEGIN {printf "%.2f%% %.2f%%", 100 * (a - b) / b, 100 * (c - d) / d}')"
  printf "%-44s %8s %6s %12s %12s %10s %10s %8.1f\n" "$label" "$dofs" "$steps" "$ux" "$uy" \
    "$dx" "$dy" "$(awk -v a="$end" -v b="$start" "BEGIN {print a - b}")" | tee -a "$OUT/study.txt"
done <<< "$cases"
