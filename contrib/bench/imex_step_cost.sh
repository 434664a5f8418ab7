#!/usr/bin/env bash
# Cost of one IMEX time step (BDF2, explicit convection, one factorisation reused) against
# one back-substitution of the same matrix, on the DFG 2D-2 scene at several refinements.
# The figures come from ifem's TimerOutput summary of one run each (so they are measured in
# the same process, and the ratio is robust to machine noise).
# Usage: contrib/bench/imex_step_cost.sh [levels (default "2 3")] [steps (default 400)]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
levels="${1:-2 3}"
steps="${2:-400}"
work="$(mktemp -d)"
printf "%-6s %8s %12s %12s %12s %12s %8s\n" level DoFs "step [ms]" "resid [ms]" "backsub [ms]" "funct [ms]" ratio
for level in $levels; do
  dt=$(python3 -c "print(0.0005 / 2**($level - 2))")
  "${IFEM:-$here/build/ifem}" "$here/prm/dfg_2d2.prm" \
    --set "Fluid grid/Initial global refinements=$level" --set "Time/Time step=$dt" \
    --set "Time/End time=$(python3 -c "print($steps * $dt)")" \
    --set "Output/Directory=$work/l$level" --set "Output/Interval=0" \
    --set "Output/Progress interval=0" > "$work/l$level.log"
  python3 - "$work/l$level.log" "$level" "$steps" <<'PY'
import re, sys
text, level, steps = open(sys.argv[1]).read(), sys.argv[2], int(sys.argv[3])
dofs = int(re.search(r"(\d+) DoFs", text).group(1))
def section(name):
    m = re.search(r"\| " + re.escape(name) + r"\s*\|\s*(\d+) \|\s*([0-9.e+-]+)s", text)
    return (int(m.group(1)), float(m.group(2))) if m else (0, 0.0)
n_back, t_back = section("fluid: back-substitute (direct)")
_, t_res = section("fluid: assemble residual")
_, t_fac = section("fluid: factorise (direct)")
_, t_mat = section("fluid: assemble matrix and residual")
_, t_fun = section("fluid: functionals")
# per step without the one-off start-up (two factorisations: BE then BDF2 coefficients)
step = (t_res + t_back) / steps
back = t_back / n_back
print("%-6s %8d %12.2f %12.2f %12.2f %12.2f %8.2f" % (level, dofs, 1e3 * step, 1e3 * t_res / steps,
      1e3 * back, 1e3 * t_fun / steps, step / back))
PY
done
echo "step = residual assembly + back-substitution (the solver's work per step);"
echo "funct = drag, lift and two point pressures (optional output), not in the ratio"
rm -rf "$work"
