#!/usr/bin/env bash
# Installs what is missing, then configures and builds ifem (Release) in ./build.
# Usage: bash contrib/setup.sh [--tests] [extra cmake arguments]
#   --tests  also builds ifem_debug (against deal.II's debug library, assertions on), with
#            which ctest runs the fast tests a second time, and installs matplotlib for the
#            bench scripts' smoke tests.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
debug_tests=OFF
if [ "${1:-}" = "--tests" ]; then
  debug_tests=ON
  shift
fi
bash "$here/contrib/install-dependencies.sh" $([ $debug_tests = ON ] && echo --bench)
echo "setup: configuring (cmake)"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DIFEM_DEBUG_TESTS=$debug_tests "$@" \
  > "$here/build.log" 2>&1 || { cat "$here/build.log"; exit 1; }
# the build takes ~15 minutes on a fresh machine (seconds with ccache): its progress lines
# are shown, everything it prints is kept in build.log
echo "setup: building in $here/build (progress below, full log in build.log)"
set +e
cmake --build "$here/build" -j "$(nproc)" 2>&1 | tee -a "$here/build.log" |
  grep --line-buffered -E '^\[ *[0-9]+%\] (Building|Linking)' |
  sed -u -E -e 's|^(\[ *[0-9]+%\]) Building CXX object (.*/)?CMakeFiles/([^/]+)\.dir/(.*)\.o$|  \1 \3: \4|' \
    -e 's|^(\[ *[0-9]+%\]) Linking CXX [a-z ]* (.*)$|  \1 linking \2|'
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  tail -n 60 "$here/build.log"
  exit 1
fi
echo "setup: built $here/build/ifem$([ $debug_tests = ON ] && echo ' and ifem_debug') (log: build.log)"
