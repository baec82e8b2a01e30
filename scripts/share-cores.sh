#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# How silt's runs share the machine's cores (issue 20): wall_seconds of summary.json for
#   - two runs started together with the default thread count, against the same two runs with
#     --threads 1 each;
#   - one run with the default thread count beside a single-threaded busy process, against the
#     same run with --threads 1 beside it;
#   - one run on the idle machine with OMP_WAIT_POLICY=passive, against the same run without it
#     (silt does not use OpenMP, so the variable should change nothing).
# for the water dam break (dx = 0.01) and the main job's case (movable bed, dx = 0.025). Each
# comparison runs `rounds` times, its two arms alternating; the table gives the median of each
# arm (of the slower run where two run at once) and their ratio. Run it on an otherwise idle
# machine; it takes about 25 minutes with the default 3 rounds on 2 cores.
#
# Usage: bash scripts/share-cores.sh [examples folder (default build/examples)] [rounds]
# Writes the table to stdout and each run's summary under a temporary folder.
set -euo pipefail

examples="${1:-build/examples}"
rounds="${2:-3}"
for program in water_dam_break movable_bed_dam_break; do
  [[ -x "$examples/$program" ]] || { echo "share-cores: $examples/$program not built" >&2; exit 2; }
done
work="$(mktemp -d)"
busy_pid=""
trap '[[ -n "$busy_pid" ]] && kill "$busy_pid" 2>/dev/null; rm -rf "$work"' EXIT

declare -A case_args=(
  [water_dam_break]="--dx 0.01 --t-end 0.1"
  [movable_bed_dam_break]="--dx 0.025 --t-end 0.2"
)

wall() { grep -o '"wall_seconds": [0-9.e+-]*' "$1/summary.json" | awk '{print $2}'; }

# run <program> <out> [env assignments...] -- [extra flags...]: one run, prints its wall time
run() {
  local program="$1" out="$2"
  shift 2
  local -a env_args=()
  while [[ $# -gt 0 && "$1" != "--" ]]; do env_args+=("$1"); shift; done
  [[ $# -gt 0 ]] && shift
  # shellcheck disable=SC2086
  env "${env_args[@]}" "$examples/$program" ${case_args[$program]} --frames-every 0 --quiet \
    --out "$out" "$@" >/dev/null
  wall "$out"
}

# pair <program> <flags...>: two runs started together, prints the slower one's wall time
pair() {
  local program="$1"
  shift
  run "$program" "$work/a" -- "$@" >"$work/a.t" &
  local first=$!
  run "$program" "$work/b" -- "$@" >"$work/b.t"
  wait "$first"
  awk 'NR == 1 || $1 > max { max = $1 } END { print max }' "$work/a.t" "$work/b.t"
}

busy_start() { bash -c 'while :; do :; done' & busy_pid=$!; }
busy_stop() { kill "$busy_pid"; wait "$busy_pid" 2>/dev/null || true; busy_pid=""; }

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "| case | comparison | default threads [s] | reference [s] | ratio |"
echo "|---|---|---:|---:|---:|"
for program in water_dam_break movable_bed_dam_break; do
  : >"$work/p_default" && : >"$work/p_one"
  : >"$work/b_default" && : >"$work/b_one"
  : >"$work/i_passive" && : >"$work/i_plain"
  for ((r = 0; r < rounds; ++r)); do
    pair "$program" >>"$work/p_default"
    pair "$program" --threads 1 >>"$work/p_one"
    busy_start
    run "$program" "$work/c" -- >>"$work/b_default"
    run "$program" "$work/c" -- --threads 1 >>"$work/b_one"
    busy_stop
    run "$program" "$work/c" OMP_WAIT_POLICY=passive -- >>"$work/i_passive"
    run "$program" "$work/c" -- >>"$work/i_plain"
  done
  row() {  # label, file of the arm measured, file of its reference
    local a b
    a="$(median <"$2")"
    b="$(median <"$3")"
    echo "| $program | $1 | $a | $b | $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", a / b }') |"
  }
  row "two at once: default threads / --threads 1 each" "$work/p_default" "$work/p_one"
  row "beside a busy process: default / --threads 1" "$work/b_default" "$work/b_one"
  row "idle: OMP_WAIT_POLICY=passive / unset" "$work/i_passive" "$work/i_plain"
done
echo
echo "threads by default: $(grep -o '"threads": [0-9]*' "$work/c/summary.json" | awk '{print $2}'); rounds: $rounds; $(date -u '+%Y-%m-%d %H:%M UTC')"
