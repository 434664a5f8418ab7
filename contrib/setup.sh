#!/usr/bin/env bash
# Installs what is missing, then configures and builds ifem (Release) in ./build.
# Usage: bash contrib/setup.sh [--tests] [extra cmake arguments]
#   --tests  also builds ifem_debug (against deal.II's debug library, assertions on), with
#            which ctest runs the fast tests a second time.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
debug_tests=OFF
if [ "${1:-}" = "--tests" ]; then
  debug_tests=ON
  shift
fi
bash "$here/contrib/install-dependencies.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DIFEM_DEBUG_TESTS=$debug_tests "$@" \
  > "$here/build.log" 2>&1 || { cat "$here/build.log"; exit 1; }
cmake --build "$here/build" -j "$(nproc)" >> "$here/build.log" 2>&1 \
  || { tail -n 60 "$here/build.log"; exit 1; }
echo "setup: built $here/build/ifem$([ $debug_tests = ON ] && echo ' and ifem_debug') (log: build.log)"
