#!/usr/bin/env bash
# The main job: installs dependencies, builds, sweeps the bundled walls and runs
# the benchmarks, leaving everything under one output folder (default: out/):
#   sweep/              the bundled default sweep (sweeps/default.yaml): runs.csv,
#                       grasps.csv, solve_times/, meta.json (README "The climb program")
#   robots.txt          every robot file validated, with its sizes
#   generated/          the C the generator wrote for each robot (a copy of the build's)
#   bench_codegen.txt   ns per call, generated code beside the hand-written Eigen model
#   bench_codegen.json  the same, machine-readable (Google Benchmark's format)
#   bench_solvers.txt   per-update solve times of every optimiser over closed-loop climbs
#   bench_solvers.csv   the same rows as CSV
# Images and the report join here as they land.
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
"$build/cli/climb" sweep --out "$out/sweep" "${sweep_flags[@]}"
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
echo "main job: results in $out (the sweep's in $out/sweep/runs.csv)" >&2
if [ "$sweep_status" -eq 3 ]; then
  echo "main job: some runs of the sweep errored (status = error in runs.csv)" >&2
  exit 3
fi
