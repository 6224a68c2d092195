#!/usr/bin/env bash
# Runs every Google Benchmark executable of a build (BUILD_DIR/bench/bench_*)
# and writes, per executable, out/bench/NAME.json (Google Benchmark's JSON),
# NAME.txt (the console output, with the ratio tables) and, for the
# predicate benchmarks, NAME.csv (ns per call and ratio to Double).
# Usage: scripts/bench.sh BUILD_DIR [extra Google Benchmark flags]
# Medians of NVIS_BENCH_REPS repetitions (default 5) of at least
# NVIS_BENCH_MIN_TIME seconds each (default 0.05).
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD_DIR [benchmark flags]" >&2
  exit 2
fi
build=$1
shift
out=out/bench
mkdir -p "$out"
reps=${NVIS_BENCH_REPS:-5}
min_time=${NVIS_BENCH_MIN_TIME:-0.05}
found=0
for exe in "$build"/bench/bench_*; do
  [ -x "$exe" ] && [ -f "$exe" ] || continue
  found=1
  name=$(basename "$exe")
  extra=()
  if [ "$name" = bench_predicates ]; then extra+=("--ratio_csv=$out/$name.csv"); fi
  echo "bench: $name -> $out/$name.{json,txt}"
  "$exe" --benchmark_repetitions="$reps" --benchmark_min_time="$min_time" \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/$name.json" \
    --benchmark_out_format=json --benchmark_color=false "${extra[@]}" "$@" | tee "$out/$name.txt"
done
if [ $found -eq 0 ]; then
  echo "bench: no benchmark executables under $build/bench (configure with -DNVIS_BUILD_BENCH=ON)" >&2
  exit 1
fi
echo "bench: results in $out/"
