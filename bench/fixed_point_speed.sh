#!/usr/bin/env bash
# Before/after of the fixed-point kernels (bench/README.md, "Integer against
# float kernels on PoCL"): BEFORE's semta_bench and this tree's, alternating,
# each with the float chain's baseline in the same process.
# Usage: bench/fixed_point_speed.sh BEFORE_BENCH [rounds]
set -euo pipefail
cd "$(dirname "$0")/.."
before=${1:?usage: bench/fixed_point_speed.sh BEFORE_BENCH [rounds]}
for round in $(seq 1 "${2:-3}"); do
  for which in before after; do
    bench=$([ "$which" = before ] && echo "$before" || echo build/release/semta_bench)
    echo "== $which, round $round, load $(cut -d' ' -f1 /proc/loadavg)"
    "$bench" --benchmark_filter='CpiKernels' --benchmark_min_time=1 --benchmark_counters_tabular=true 2>&1 |
      grep -E '^(Benchmark|BM_)'
  done
done
