#!/usr/bin/env bash
# Turek-Hron CSM1 (static flag under gravity, St Venant-Kirchhoff): for each refinement
# level, solid DoFs, the tip displacement u_x(A), u_y(A), their relative errors against the
# reference values (-7.18767e-3, -66.1023e-3; Turek & Hron 2006, finest values) and the wall
# time of the run.
# Usage: contrib/bench/csm1.sh [max level (default 3)] [degree (default 2)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ifem="${IFEM:-$here/build/ifem}"
max_level="${1:-3}"
degree="${2:-2}"
work="$(mktemp -d)"
printf "%-5s %8s %14s %10s %14s %10s %8s\n" level DoFs u_x err_u_x u_y err_u_y wall_s
for level in $(seq 0 "$max_level"); do
  start=$(date +%s.%N)
  "$ifem" "$here/prm/csm1.prm" --no-timing \
    --set "Solid grid/Initial global refinements=$level" --set "Solid/Degree=$degree" \
    --set "Output/Directory=$work/l$level" --set "Output/Interval=0" > "$work/l$level.log"
  end=$(date +%s.%N)
  python3 - "$work/l$level.log" "$level" "$start" "$end" <<'PY'
import re, sys
log, level, start, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
text = open(log).read()
dofs = int(re.search(r"(\d+) DoFs", text).group(1))
ux, uy = map(float, re.search(r"point 0 \(.*\): u = (\S+) (\S+)", text).groups())
rx, ry = -7.18767e-3, -66.1023e-3
print("%-5s %8d %14.6e %10.2e %14.6e %10.2e %8.2f" % (
    level, dofs, ux, abs(ux - rx) / abs(rx), uy, abs(uy - ry) / abs(ry), end - start))
PY
done
rm -rf "$work"
