#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Times one Google Benchmark program from two builds, interleaved (old, new, old, new, ...) so
# that the machine's drifts in speed fall on both alike, and prints for every benchmark the
# median over the rounds of each build's per-round median, and new / old. Run it on an otherwise
# idle machine.
#
# Usage: bash scripts/compare-benchmarks.sh <old binary> <new binary> <benchmark filter regex>
#          [rounds (default 5)] [repetitions per run (default 3)]
# Environment: SILT_NUM_THREADS as for the benchmarks themselves (e.g. 2).
# Example: SILT_NUM_THREADS=2 bash scripts/compare-benchmarks.sh build-old/bench/bench_solver_step \
#            build/bench/bench_solver_step 'BM_(WaterDamBreak|MovableBed)Step/100' 6
set -euo pipefail

if [[ $# -lt 3 ]]; then
  sed -n '2,13p' "$0"
  exit 2
fi
old="$1" new="$2" filter="$3" rounds="${4:-5}" repetitions="${5:-3}"
for binary in "$old" "$new"; do
  [[ -x "$binary" ]] || { echo "compare-benchmarks: $binary is not an executable" >&2; exit 2; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run() {  # binary, output file: appends "name real_time unit" of each benchmark's median
  "$1" --benchmark_filter="$filter" --benchmark_repetitions="$repetitions" \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, '$1 ~ /_median"?$/ { gsub(/"/, "", $1); sub(/_median$/, "", $1); print $1, $3, $5 }' \
      >>"$2"
}
for ((round = 1; round <= rounds; ++round)); do
  run "$old" "$work/old"
  run "$new" "$work/new"
  echo "round $round of $rounds done" >&2
done

median() {  # file, benchmark name: the median of its times
  awk -v name="$2" '$1 == name { print $2 }' "$1" | sort -g |
    awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
printf '%-48s %12s %12s %8s   (%s rounds x %s repetitions, medians)\n' benchmark old new new/old \
  "$rounds" "$repetitions"
for name in $(awk '{ print $1 }' "$work/old" | sort -u); do
  unit="$(awk -v name="$name" '$1 == name { print $3; exit }' "$work/old")"
  a="$(median "$work/old" "$name")"
  b="$(median "$work/new" "$name")"
  printf '%-48s %9.3f %s %9.3f %s %8.3f\n' "$name" "$a" "$unit" "$b" "$unit" \
    "$(awk -v a="$a" -v b="$b" 'BEGIN { print b / a }')"
done
