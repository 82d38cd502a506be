#!/usr/bin/env bash
# Builds the given CMake targets in BUILD_DIR with JOBS parallel jobs and says how long it
# took. Before a first build (no target built yet) it says what to expect.
# Usage: scripts/timed-build.sh BUILD_DIR JOBS TARGET...
set -euo pipefail
BUILD_DIR=$1
JOBS=$2
shift 2
first=1
for t in "$@"; do
  [ -x "$BUILD_DIR/bin/$t" ] && first=0
done
if [ "$first" = 1 ]; then
  # Measured on a 2-core machine without a compiler cache (README, "Set-up").
  echo "build: $* (a first build: about 7 minutes on 2 idle cores; later builds compile only what changed)"
fi
start=$(date +%s)
cmake --build "$BUILD_DIR" -j "$JOBS" --target "$@" -- --no-print-directory
secs=$(( $(date +%s) - start ))
echo "build: $* done in $((secs / 60)) min $((secs % 60)) s"
