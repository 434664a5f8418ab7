#!/usr/bin/env bash
# Installs what is missing, then configures and builds ifem (Release) in ./build.
# Usage: bash contrib/setup.sh [extra cmake arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/contrib/install-dependencies.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release "$@" > "$here/build.log" 2>&1 \
  || { cat "$here/build.log"; exit 1; }
cmake --build "$here/build" -j "$(nproc)" >> "$here/build.log" 2>&1 \
  || { tail -n 60 "$here/build.log"; exit 1; }
echo "setup: built $here/build/ifem (log: build.log)"
