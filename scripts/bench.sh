#!/usr/bin/env bash
# Runs every Google Benchmark binary (medians over repetitions) and `lion bench` when present.
set -euo pipefail
BUILD_DIR=${1:-build}
OUT=${LION_BENCH_OUT:-bench-out}
mkdir -p "$OUT"
shopt -s nullglob
for b in "$BUILD_DIR"/bin/bench_*; do
  name=$(basename "$b")
  echo "== $name =="
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
       --benchmark_out="$OUT/$name.json" --benchmark_out_format=json
done
