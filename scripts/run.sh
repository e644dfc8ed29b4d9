#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs what climbmpc can run
# today on the bundled robots, leaving everything under one output folder
# (default: out/):
#   robots.txt          every robot file validated, with its sizes
#   generated/          the C the generator wrote for each robot (a copy of the build's)
#   bench_codegen.txt   ns per call, generated code beside the hand-written Eigen model
#   bench_codegen.json  the same, machine-readable (Google Benchmark's format)
#   bench_solvers.txt   per-update solve times of every optimiser over closed-loop climbs
#   bench_solvers.csv   the same rows as CSV
# The climbing pipeline (climb run / sweep / report) joins here as it lands.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/out}")"
cd "$root"
bash scripts/install-deps.sh

build=build/release
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"

mkdir -p "$out/generated"
"$build/codegen/climb-codegen" check codegen/robots/*.yaml | tee "$out/robots.txt"
cp "$build"/generated/*.c "$build"/generated/*.h "$out/generated/"
"$build/codegen/bench/climb-bench-codegen" \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_codegen.json" --benchmark_out_format=json | tee "$out/bench_codegen.txt"
"$build/solver/bench/climb-bench-solvers" --repetitions 3 --csv "$out/bench_solvers.csv" | tee "$out/bench_solvers.txt"
echo "main job: results in $out" >&2
