#!/usr/bin/env bash
# The main job: installs dependencies, builds, sweeps the bundled walls and runs
# the benchmarks, leaving everything under one output folder (default: out/):
#   sweep/              the bundled default sweep (sweeps/default.yaml): runs.csv,
#                       grasps.csv, solve_times/, trace/, images/ (climb overviews,
#                       frames, GIFs), meta.json (README "The climb program")
#   robots.txt          every robot file validated, with its sizes
#   generated/          the C the generator wrote for each robot (a copy of the build's)
#   bench_codegen.txt   ns per call, generated code beside the hand-written Eigen model
#   bench_codegen.json  the same, machine-readable (Google Benchmark's format)
#   bench_solvers.txt   per-update solve times of every optimiser over closed-loop climbs
#   bench_solvers.csv   the same rows as CSV
#   sweep/report.html   the report on the sweep (and report.md, report/ with its plots)
#   sweep/compare.html  when an earlier sweep is in sweep/previous-<time>/: the newest
#                       one against this one (and compare.md; README "Reports and compare")
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/out}")"
cd "$root"
bash scripts/install-deps.sh

build=build/release
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"

# The sweep first: it is what the nightly job's readers look at. A second run
# moves the earlier sweep into sweep/previous-<time>/ (--force), never over it.
sweep_flags=()
if [ -e "$out/sweep/runs.csv" ]; then sweep_flags+=(--force); fi
set +e
"$build/cli/climb" sweep --images --out "$out/sweep" "${sweep_flags[@]}"
sweep_status=$?
set -e
if [ "$sweep_status" -ne 0 ] && [ "$sweep_status" -ne 3 ]; then
  echo "main job: the sweep failed (exit $sweep_status)" >&2
  exit "$sweep_status"
fi

mkdir -p "$out/generated"
"$build/codegen/climb-codegen" check codegen/robots/*.yaml | tee "$out/robots.txt"
cp "$build"/generated/*.c "$build"/generated/*.h "$out/generated/"
"$build/codegen/bench/climb-bench-codegen" \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_codegen.json" --benchmark_out_format=json | tee "$out/bench_codegen.txt"
"$build/solver/bench/climb-bench-solvers" --repetitions 3 --csv "$out/bench_solvers.csv" | tee "$out/bench_solvers.txt"
# Against the newest earlier sweep, if any: informative here (a nightly job that should
# fail on a regression runs `climb compare` itself and checks its exit code, 1).
previous="$(ls -d "$out/sweep"/previous-* 2>/dev/null | sort | tail -n 1 || true)"
if [ -n "$previous" ] && [ -e "$previous/runs.csv" ]; then
  set +e
  "$build/cli/climb" compare "$previous" "$out/sweep"
  compare_status=$?
  set -e
  if [ "$compare_status" -eq 1 ]; then echo "main job: regressions against $previous (see $out/sweep/compare.html)" >&2; fi
fi
# Last, the report: what a reader opens first.
"$build/cli/climb" report "$out/sweep"
echo "main job: results in $out (the sweep's in $out/sweep/runs.csv; open $out/sweep/report.html)" >&2
if [ "$sweep_status" -eq 3 ]; then
  echo "main job: some runs of the sweep errored (status = error in runs.csv)" >&2
  exit 3
fi
