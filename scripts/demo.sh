#!/usr/bin/env bash
# The main job on the built-in simulated scenario. Grows as the modules land.
set -euo pipefail
BUILD_DIR=${1:-build}
LION="$BUILD_DIR/bin/lion"
OUT=${LION_DEMO_OUT:-demo-out}
mkdir -p "$OUT"
echo "== lion $($LION --version | cut -d' ' -f2): demo =="
"$LION" config --dump > "$OUT/config.yaml"
echo "effective default config written to $OUT/config.yaml"
