#!/bin/bash
# Error against run time for falling_disk_stokes_uniform.prm (mu = 10, Eq. 24 = 1.75234
# cm/s; the references: falling_disk_reference.py).
#
# Usage: contrib/bench/falling_disk_study.sh [CASES_FILE]
#
# Each case is one line "label | --set ... --set ...": the overrides of the base scene.
# Without a file, the cases below. For each case the script runs ifem (IFEM=build/ifem by
# default), extrapolates the terminal velocity with falling_disk_terminal.py and prints
# one table row: label, fluid DoFs (with Mesh adaptation: after the start's adaptation),
# steps, terminal velocity, error against Eq. 24, wall time. Two default cases are unstable
# by the start-up guard (doc/ifem.md: the FE kernel on L0, sign-flip eigenvalue 1.04, and
# with a Q2 disk, 1.02) and run with it overridden, as measured. The rows go to stdout and
# to $OUT/study.txt (OUT=output/falling_disk_study). T0 (default 0.05) is the first sample
# of the terminal-velocity extrapolation.
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/falling_disk_study}
mkdir -p "$OUT"

default_cases() {
  cat <<'CASES'
L0 rkpm a=2 Q1 | --set "Coupling/Kernel=rkpm"
L0 fe Q1 (weakly unstable) | --set "Coupling/Kernel=fe" --set "IFEM/Allow unstable time step=true"
L0 peskin Q1 (square cells) | --set "Coupling/Kernel=peskin" --set "Fluid grid/Arguments=40, 100 : 0, 0 : 2, 5 : true"
L0 rkpm a=2 Q2 disk | --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=2"
L0 fe Q2 disk (unstable) | --set "Coupling/Kernel=fe" --set "Solid/Degree=2" --set "Solid grid/Initial global refinements=2" --set "IFEM/Allow unstable time step=true"
L1 rkpm a=2 Q1 | --set "Fluid grid/Initial global refinements=1" --set "Solid grid/Initial global refinements=4"
L1 fe Q1 | --set "Coupling/Kernel=fe" --set "Fluid grid/Initial global refinements=1" --set "Solid grid/Initial global refinements=4"
L0 rkpm dt=5e-5 | --set "Time/Time step=5e-5"
CASES
}

if [ -n "$1" ]; then cases=$(cat "$1"); else cases=$(default_cases); fi

printf "%-32s %8s %6s %10s %9s %8s\n" case DoFs steps v_t error wall | tee "$OUT/study.txt"
n=0
while IFS= read -r line; do
  [ -z "$line" ] && continue
  n=$((n + 1))
  label=${line%%|*}
  label=$(echo $label)
  overrides=${line#*|}
  dir="$OUT/case$n"
  start=$(date +%s.%N)
  if eval "\"$IFEM\" \"$root/prm/falling_disk_stokes_uniform.prm\" $overrides --set \"Output/Directory=$dir\" --set Output/Interval=0" > "$dir.log" 2>&1; then
    wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
    # with Mesh adaptation, the DoFs after the start's adaptation
    dofs=$(sed -n 's/.*at the start [0-9]* cells, \([0-9]*\) fluid DoFs.*/\1/p' "$dir.log")
    [ -n "$dofs" ] || dofs=$(sed -n 's/^Fluid: [0-9]* cells, \([0-9]*\) DoFs.*/\1/p' "$dir.log")
    steps=$(($(wc -l < "$dir/solid_quantities.csv") - 2))
    res=$(python3 "$here/falling_disk_terminal.py" "$dir/solid_quantities.csv" --t0 "${T0:-0.05}")
    v=$(echo "$res" | sed -n 's/.*extrapolated \([0-9.e+-]*\);.*/\1/p')
    err=$(echo "$res" | sed -n 's/^relative error: .*extrapolated \([0-9.%+-]*\).*/\1/p')
    printf "%-32s %8s %6s %10s %9s %7.1fs\n" "$label" "$dofs" "$steps" "$v" "$err" "$wall" | tee -a "$OUT/study.txt"
  else
    printf "%-32s %8s %6s %10s %9s %8s\n" "$label" - - "failed" "$(tail -1 "$dir.log" | cut -c1-40)" - | tee -a "$OUT/study.txt"
  fi
done <<< "$cases"
