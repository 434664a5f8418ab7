#!/bin/bash
# The cost of a semi-implicit step against an explicit one on the same mesh, for a solid
# that moves (issue 18's measure): contrib/bench/semi_implicit_moving_disk.prm, 100
# semi-implicit steps of dt = 5e-4, and the same scene with the explicit coupling (100 steps
# of dt = 1e-5, allowed although unstable: the cost of a step does not depend on it). The
# per-step cost is taken between the progress lines of step 20 and the last step, so that
# the start-up (the sign-flip eigenvalue, the first factorisations, J^-1 on the first band)
# is not in it; the total wall times are printed too. Both runs one after the other: the
# ratio is measured in one sitting (the machine's speed varies from day to day).
#
# Usage: IFEM=build/ifem contrib/bench/semi_implicit_cost.sh [--short]
# --short: 30 steps each (the smoke test). Last line:
#   semi-implicit / explicit per step R (S ms / E ms), walls W_s s / W_e s
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/semi_implicit_cost}
mkdir -p "$OUT"
steps=100
if [ "${1:-}" = "--short" ]; then steps=30; fi

run() { # label, extra settings...
  local label=$1
  shift
  "$IFEM" "$here/semi_implicit_moving_disk.prm" --set "Output/Directory=$OUT/$label" "$@" \
    > "$OUT/$label.log" 2>&1 || { cat "$OUT/$label.log"; exit 1; }
}
run semi_implicit --set "Time/End time=$(python3 -c "print($steps * 5e-4)")"
run explicit --set "IFEM/Coupling scheme=explicit" --set "IFEM/Allow unstable time step=true" \
  --set "Time/Time step=1e-5" --set "Time/End time=$(python3 -c "print($steps * 1e-5)")"

per_step() { # log -> ms per step between step 20 and the last progress line
  awk '/^  step /{for(i=1;i<=NF;i++) if($i=="wall") w=$(i+2); s=$2; if(s==20) w20=w}
       END{printf "%.1f", 1000*(w-w20)/(s-20)}' "$1"
}
wall() { awk '/^  wall time /{print $3}' "$1"; }
s=$(per_step "$OUT/semi_implicit.log")
e=$(per_step "$OUT/explicit.log")
grep "semi-implicit solves" "$OUT/semi_implicit.log" || true
echo "semi-implicit / explicit per step $(python3 -c "print(f'{$s/$e:.2f}')") ($s ms / $e ms), walls $(wall "$OUT/semi_implicit.log") s / $(wall "$OUT/explicit.log") s"
