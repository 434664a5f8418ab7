#!/usr/bin/env bash
# The paper's disk (prm/falling_disk.prm) on the fluid mesh one level finer around it,
# coupled at the Gauss points of its 80 cells, dt = 4e-4, for 25 steps: once with the
# nodes' lumped masses as the excess inertia (the start-up guard's eigenvalue above 1, the
# run let go with Allow unstable time step) and once with the points' own inertia (the
# default, Inertia mass = automatic). Prints each run's exit status, its sign-flip
# eigenvalue and the last time it reached. Usage: IFEM=path/to/ifem bash this SCENE
set -u
scene="$1"
run() {
  local name="$1"
  shift
  "$IFEM" "$scene" --set "Mesh adaptation/Levels=1" --set "Solid grid/Initial global refinements=2" \
    --set "Coupling/Points=quadrature" --set "Coupling/Point density=1" \
    --set "Time/Time step=4e-4" --set "Time/End time=0.01" --set "Output/Interval=0" \
    --set "Output/Directory=$name" "$@" > "$name.log" 2>&1
  echo "$name: exit status $?, $(grep -o 'lambda = [0-9.]*' "$name.log" | head -1), last time $(tail -1 "$name/solid_quantities.csv" | cut -d, -f1)"
}
run lumped --set "IFEM/Inertia mass=lumped" --set "IFEM/Allow unstable time step=true"
run consistent
