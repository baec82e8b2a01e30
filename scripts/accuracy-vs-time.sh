#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# What accuracy costs in time (docs/accuracy-vs-time.md): installs missing Debian build
# dependencies, gnuplot and python3 (as root), configures a Release build with warnings as
# errors, builds bench/accuracy_cost and the granular_collapse and submerged_collapse examples,
# runs the sweep one simulation at a time on one thread, and writes
#   docs/data/accuracy_vs_time.csv   every run: run (its number in the figure),case,knob,setting,
#                                    particles,steps,wall_s,error,error_measure,repeats,pareto
#                                    (1: on its case's Pareto front)
#   docs/data/granular_collapse.csv  the granular_collapse runs: runout and wall time
#   docs/data/policy_cost.csv        dam-break step time and bytes per particle per policy
#   docs/figures/accuracy_vs_time.png  error against wall time, log-log, one panel per case
# The page's text and tables are written by hand from these. Example outputs and the raw rows
# go under SILT_OUT_DIR. About 10 minutes on a shared 2-core machine, plus the build. Works from
# any current folder.
#
# Usage: bash scripts/accuracy-vs-time.sh [--quick]
#   --quick  every run shortened (a smoke check of the whole chain, under a minute after the
#            build); writes the CSVs and the figure under SILT_OUT_DIR/quick/, not docs/.
# Environment: SILT_BUILD_DIR  build folder, relative to the repository root
#                              (default: build-accuracy)
#              SILT_JOBS       parallel build jobs (default: 1)
#              SILT_OUT_DIR    example outputs (default: out/accuracy-vs-time)
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
# shellcheck source-path=SCRIPTDIR/..
source scripts/lib/deps.sh

silt_parse_quick "${BASH_SOURCE[0]}" "$@"

build_dir="${SILT_BUILD_DIR:-build-accuracy}"
[[ "$build_dir" == /* ]] || build_dir="$repo_root/$build_dir"
jobs="${SILT_JOBS:-1}"
out_dir="${SILT_OUT_DIR:-out/accuracy-vs-time}"
[[ "$out_dir" == /* ]] || out_dir="$repo_root/$out_dir"
if ((quick)); then
  data_dir="$out_dir/quick"
  figure_dir="$out_dir/quick"
else
  data_dir="$repo_root/docs/data"
  figure_dir="$repo_root/docs/figures"
fi
python=/usr/bin/python3
sweep_start=$(date +%s)

silt_ensure_deps
silt_ensure_plot_tools

silt_phase "Configuring (Release, warnings as errors) in $build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSILT_WARNINGS_AS_ERRORS=ON \
  -DSILT_BUILD_EXAMPLES=ON -DSILT_BUILD_BENCHMARKS=ON -DSILT_BUILD_TESTS=OFF
silt_phase "Building accuracy_cost, granular_collapse, submerged_collapse with $jobs jobs"
cmake --build "$build_dir" -j "$jobs" --target accuracy_cost granular_collapse submerged_collapse

export SILT_NUM_THREADS=1
mkdir -p "$out_dir" "$data_dir" "$figure_dir"
quick_flag=()
if ((quick)); then
  quick_flag=(--quick)
fi
raw="$out_dir/raw"
mkdir -p "$raw"

silt_phase "Analytic cases (bench/accuracy_cost analytic)"
"$build_dir/bench/accuracy_cost" analytic "${quick_flag[@]}" | tee "$raw/analytic.csv"

# granular_collapse: l0 = 0.053 m; l0/25 and l0/50, or l0/10 and l0/20 with --quick.
if ((quick)); then
  dx_coarse=0.0053 dx_fine=0.00265 gc_extra=(--t-end 0.02) sc_args=(--dx 0.006 --t-end 0.05)
else
  dx_coarse=0.00212 dx_fine=0.00106 gc_extra=() sc_args=(--dx 0.004)
fi
gc_limit=360 sc_limit=300 # s: runs past these are stopped and left out
printf 'knob,setting,dx,summary\n' >"$raw/granular_runs.csv"
skipped=()

# run_granular KNOB SETTING DX [FLAGS...]: one granular_collapse run; its summary is read later.
run_granular() {
  local knob="$1" setting="$2" dx="$3"
  shift 3
  local name="gc_${knob}_${setting}"
  name="${name//[^A-Za-z0-9_.]/_}"
  silt_phase "granular_collapse --dx $dx $* ($knob: $setting)"
  if timeout "$gc_limit" "$build_dir/examples/granular_collapse" --dx "$dx" --threads 1 \
    --frames-every 0 --quiet --out "$out_dir/$name" "${gc_extra[@]}" "$@"; then
    printf '%s,%s,%s,%s\n' "$knob" "$setting" "$dx" "$out_dir/$name/summary.json" \
      >>"$raw/granular_runs.csv"
  else
    echo "left out: granular_collapse --dx $dx $* (exit $?, limit $gc_limit s)"
    skipped+=("granular_collapse --dx $dx $* (over $gc_limit s or failed)")
  fi
}

run_granular resolution "l0/50 implicit eta_max 1e4" "$dx_fine"
run_granular resolution "l0/25 implicit eta_max 1e4" "$dx_coarse"
for eta in 1 10 100 1000; do
  run_granular "eta_max explicit" "explicit eta_max $eta" "$dx_coarse" \
    --viscous-stage explicit --eta-max "$eta"
done
for eta in 5e3 2e4; do
  run_granular "eta_max implicit" "implicit eta_max $eta" "$dx_coarse" --eta-max "$eta"
done
run_granular "viscous_tolerance" "implicit tolerance 1e-9" "$dx_coarse" --viscous-tolerance 1e-9

silt_phase "submerged_collapse ${sc_args[*]}"
sc_summary=""
if timeout "$sc_limit" "$build_dir/examples/submerged_collapse" "${sc_args[@]}" --threads 1 \
  --frames-every 0 --quiet --out "$out_dir/submerged_collapse"; then
  sc_summary="$out_dir/submerged_collapse/summary.json"
else
  skipped+=("submerged_collapse ${sc_args[*]} (over $sc_limit s or failed)")
fi

silt_phase "Step cost of the optional policies (bench/accuracy_cost policies)"
"$build_dir/bench/accuracy_cost" policies "${quick_flag[@]}" | tee "$data_dir/policy_cost.csv"

silt_phase "Collecting $data_dir/accuracy_vs_time.csv and granular_collapse.csv"
"$python" - "$raw" "$data_dir" "$sc_summary" <<'EOF'
import csv, json, sys

raw, data_dir, sc_summary = sys.argv[1:4]
rows = list(csv.DictReader(open(f"{raw}/analytic.csv")))

# granular_collapse: error = |runout - reference| / reference, the reference being the finest
# run (l0/50, implicit, eta_max 1e4: the first in granular_runs.csv).
runs = list(csv.DictReader(open(f"{raw}/granular_runs.csv")))
summaries = [json.load(open(r["summary"])) for r in runs]
if runs and runs[0]["setting"].startswith("l0/50"):
    reference = summaries[0]["runout_m"]
else:
    reference = None
fields = ["knob", "setting", "dx", "viscous_stage", "eta_max_pa_s", "viscous_tolerance",
          "particles", "steps", "wall_s", "runout_m", "normalised_runout",
          "runout_rel_diff_vs_l0_50", "stop_time_s", "viscous_iterations_mean"]
with open(f"{data_dir}/granular_collapse.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(fields)
    for r, s in zip(runs, summaries):
        diff = abs(s["runout_m"] - reference) / reference if reference else float("nan")
        w.writerow([r["knob"], r["setting"], r["dx"], s.get("viscous_stage", ""),
                    s["eta_max_pa_s"], s.get("viscous_tolerance", ""), s["particles"],
                    s["steps"], f'{s["wall_seconds"]:.4g}', f'{s["runout_m"]:.5f}',
                    f'{s["normalised_runout"]:.4f}', f"{diff:.4g}", s.get("stop_time_s"),
                    s.get("viscous_iterations_mean", "")])
        rows.append({"case": "granular_collapse", "knob": r["knob"], "setting": r["setting"],
                     "particles": s["particles"], "steps": s["steps"],
                     "wall_s": f'{s["wall_seconds"]:.6g}', "error": f"{diff:.6g}",
                     "error_measure": "runout_rel_diff_vs_l0_50", "repeats": 1})
if sc_summary:
    s = json.load(open(sc_summary))
    rx = {k: v for k, v in s.items() if k.startswith("rx_t")}
    print("submerged_collapse:", json.dumps(rx), "wall", s["wall_seconds"], "s,",
          "front_error_max", s.get("front_error_max"))
    rx = {k: v for k, v in rx.items() if v is not None}  # none before 0.66 s (--quick)
if sc_summary and rx:
    rows.append({"case": "submerged_collapse", "knob": "resolution",
                 "setting": f'dx {s["dx"] * 1000:g} mm', "particles": s["particles"],
                 "steps": s["steps"], "wall_s": f'{s["wall_seconds"]:.6g}',
                 "error": f"{max(rx.values()):.6g}", "error_measure": "max_Rx_vs_measured",
                 "repeats": 1})

# Pareto front per case: a run is on it if no other run of its case is both faster and at
# least as accurate. Zero errors (the reference run) cannot be drawn on log axes.
for r in rows:
    faster_better = [o for o in rows if o["case"] == r["case"] and o is not r and
                     float(o["wall_s"]) <= float(r["wall_s"]) and
                     float(o["error"]) <= float(r["error"]) and
                     (float(o["wall_s"]) < float(r["wall_s"]) or
                      float(o["error"]) < float(r["error"]))]
    r["pareto"] = int(not faster_better and float(r["error"]) > 0)
for k, r in enumerate(rows, 1):
    r["run"] = k
columns = ["run", "case", "knob", "setting", "particles", "steps", "wall_s", "error",
           "error_measure", "repeats", "pareto"]
with open(f"{data_dir}/accuracy_vs_time.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
    w.writeheader()
    w.writerows(rows)
print(f"{len(rows)} runs; granular reference runout {reference} m")
EOF

silt_phase "Plotting $figure_dir/accuracy_vs_time.png"
# The Pareto fronts and the label positions, from the CSV alone (so that the figure can be
# redrawn from docs/data without the runs).
"$python" scripts/accuracy_figure_data.py "$data_dir/accuracy_vs_time.csv" "$out_dir"
gnuplot -e "csv='$data_dir/accuracy_vs_time.csv'" -e "figure_data='$out_dir'" \
  -e "output='$figure_dir/accuracy_vs_time.png'" scripts/plot_accuracy_vs_time.gp

for line in "${skipped[@]+"${skipped[@]}"}"; do
  echo "left out: $line"
done
silt_phase "Sweep done in $(($(date +%s) - sweep_start)) s: $data_dir, $figure_dir"
