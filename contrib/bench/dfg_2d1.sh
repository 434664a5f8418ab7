#!/usr/bin/env bash
# DFG 2D-1 (steady, Re = 20): for each refinement level, DoFs, cD, cL, dp, their relative
# errors against the reference values (John & Matthies 2001) and the wall time of the run.
# Usage: contrib/bench/dfg_2d1.sh [max level (default 4)] [mpi ranks (default 1)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ifem="${IFEM:-$here/build/ifem}"
max_level="${1:-4}"
ranks="${2:-1}"
launch=()
if [ "$ranks" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  launch=(mpirun -np "$ranks" --oversubscribe)
fi
work="$(mktemp -d)"
printf "%-5s %8s %14s %10s %14s %10s %12s %10s %8s\n" level DoFs cD err_cD cL err_cL dp err_dp wall_s
for level in $(seq 0 "$max_level"); do
  start=$(date +%s.%N)
  "${launch[@]}" "$ifem" "$here/prm/dfg_2d1.prm" --no-timing \
    --set "Fluid grid/Initial global refinements=$level" \
    --set "Output/Directory=$work/l$level" --set "Output/Interval=0" > "$work/l$level.log"
  end=$(date +%s.%N)
  python3 - "$work/l$level.log" "$level" "$start" "$end" <<'PY'
import re, sys
log, level, start, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
text = open(log).read()
dofs = int(re.search(r"(\d+) DoFs", text).group(1))
val = {k: float(v) for k, v in re.findall(r"(cD_2|cL_2|dp) = ([-+0-9.eE]+)", text)}
ref = {"cD_2": 5.57953523384, "cL_2": 0.010618948146, "dp": 0.11752016697}
err = {k: abs(val[k] - ref[k]) / abs(ref[k]) for k in ref}
print("%-5s %8d %14.8f %10.2e %14.8f %10.2e %12.8f %10.2e %8.2f" % (
    level, dofs, val["cD_2"], err["cD_2"], val["cL_2"], err["cL_2"], val["dp"], err["dp"], end - start))
PY
done
rm -rf "$work"
