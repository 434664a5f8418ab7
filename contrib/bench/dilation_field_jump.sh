#!/bin/bash
# The RKPM dilation per cell against continuous (Coupling/Dilation field) on a falling disk
# whose points cross a refinement level boundary: prm/falling_disk_stokes_uniform.prm (mu =
# 10, Eq. 24 = 1.75234 cm/s) on a 20 x 50 mesh refined once more in the box |x - 1| < 0.5, y > 2.9,
# so that the disk (centre y = 3, radius 0.25) falls out of the fine patch during the run.
# Per case: the centroid's final velocity and its error against Eq. 24 (the interface
# error of this coarse mesh, not the point here), the largest centroid acceleration
# |dv/dt| and the largest change of it from one step to the next over the second half of
# the run (where points cross the level boundary; the disk is near its terminal velocity,
# so both should be small), and the wall time. Both cases run at once (2 cores).
#
# Usage: contrib/bench/dilation_field_jump.sh   (IFEM=build/ifem, OUT=output/dilation_field_jump)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
IFEM=${IFEM:-$root/build/ifem}
OUT=${OUT:-output/dilation_field_jump}
mkdir -p "$OUT"
for field in "per cell" continuous; do
  name=${field// /_}
  mkdir -p "$OUT/$name"
  cat > "$OUT/$name/scene.prm" <<PRM
include $root/prm/falling_disk_stokes_uniform.prm
subsection Fluid grid
  set Arguments = 10, 25 : 0, 0 : 2, 5 : true
  set Initial global refinements = 1
  set Local refinement = (abs(x - 1) < 0.5) * (y > 2.9)
end
subsection Coupling
  set Dilation field = $field
end
subsection Output
  set Directory = $OUT/$name
  set Interval = 0
  set Progress interval = 0
end
PRM
  ( start=$(date +%s.%N)
    "$IFEM" --no-timing "$OUT/$name/scene.prm" > "$OUT/$name/run.log" 2>&1
    python3 -c "print($(date +%s.%N) - $start)" > "$OUT/$name/wall" ) &
done
wait
python3 - "$OUT" <<'PY'
import csv, sys
out = sys.argv[1]
print("%-10s %12s %10s %14s %18s %8s" % ("dilation", "v_y(end)", "vs Eq. 24", "max |a|", "max |a_k+1 - a_k|", "wall s"))
for name in ["per_cell", "continuous"]:
    rows = list(csv.DictReader(open(f"{out}/{name}/solid_quantities.csv")))
    t = [float(r["time"]) for r in rows]
    v = [float(r["centroid_vy"]) for r in rows]
    a = [(v[i + 1] - v[i]) / (t[i + 1] - t[i]) for i in range(len(v) - 1)]
    h = len(a) // 2
    jump = max(abs(a[i + 1] - a[i]) for i in range(h, len(a) - 1))
    wall = float(open(f"{out}/{name}/wall").read())
    print("%-10s %12.6f %9.2f%% %13.4g %18.4g %8.1f" % (name.replace("_", " "), v[-1], 100 * (-v[-1] - 1.75234) / 1.75234, max(abs(x) for x in a[h:]), jump, wall))
PY
