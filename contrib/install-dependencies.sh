#!/usr/bin/env bash
# Installs the Debian packages ifem needs, and only those that are missing.
# Idempotent: a second run does nothing but check. Run as root (or with sudo).
# With --bench also matplotlib (the bench scripts' smoke tests of the test suite draw
# their figures); with --plots also VTK's Python module for the field pictures (run the
# figure scripts with /usr/bin/python3); with --doc also doxygen (the `doc` target: the
# API reference and the tutorial pages).
set -euo pipefail

packages=(
  libdeal.ii-dev   # deal.II 9.4 with Trilinos, p4est, PETSc, METIS, HDF5, UMFPACK, MUMPS, Boost
  numdiff          # numeric comparison of test output (deal.II's test macros need it)
  cmake
  g++
  make
  ccache           # makes rebuilds fast; optional, used when present
  openmpi-bin      # mpirun for the MPI tests
  python3          # benchmark scripts under contrib/bench
  # an optimised BLAS/LAPACK in place of the reference one that libdeal.ii-dev brings (it
  # takes over libblas.so.3 and liblapack.so.3): MUMPS's factorisations and the dense LU
  # of the semi-implicit coupling run several times faster; serial, so that it does not
  # start threads under MPI
  libopenblas0-serial
  libmumps-dev     # MUMPS, called directly by the capacitance solver (libdeal.ii-dev brings it too)
)
if [ "${1:-}" = "--bench" ]; then
  packages+=(python3-matplotlib)
fi
if [ "${1:-}" = "--plots" ]; then
  packages+=(python3-matplotlib python3-vtk9)
fi
if [ "${1:-}" = "--doc" ]; then
  packages+=(doxygen)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-dependencies: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"
