#!/usr/bin/env bash
# Fuzzes the readers of files from outside with libFuzzer (clang's, from Debian): wall,
# sweep and robot files and results folders (tests/fuzz/). Builds build/fuzz with
# -DCLIMB_FUZZ=ON (only the reader sources), then runs each target for
# CLIMB_FUZZ_SECONDS (default 20) from its seed corpus tests/fuzz/corpus/<target>/, two
# targets at a time. New inputs go to build/fuzz/corpus/ (not the repository); a crash,
# leak, timeout or out-of-memory input is written to build/fuzz/artifacts/ and fails the
# script: make it a regression test (tests/test_hostile_input.cpp) and fix the reader.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${CLIMB_FUZZ_SECONDS:-20}"
build="build/fuzz"
targets=(fuzz_wall fuzz_sweep fuzz_robot fuzz_results)

echo "== fuzz build ==" >&2
cmake -S . -B "$build" -G Ninja -DCLIMB_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j "$(nproc)"

mkdir -p "$build/artifacts"
run_target() {  # name
  local t="$1" work="$build/corpus/$1" dict=tests/fuzz/yaml.dict
  [ "$t" = fuzz_results ] && dict=tests/fuzz/results.dict
  mkdir -p "$work"
  # -timeout: one input over 10 s is a hang; -rss_limit_mb: the readers' bounds are far below.
  if ! "$build/tests/fuzz/$t" "$work" "tests/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -dict="$dict" -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
      >"$build/$t.log" 2>&1; then
    echo "fuzz: $t FAILED (log $build/$t.log; input in $build/artifacts/):" >&2
    tail -n 40 "$build/$t.log" >&2
    return 1
  fi
  echo "fuzz: $t ok ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/$t.log" | grep -o '[0-9]*$') inputs in ${seconds} s)" >&2
}

echo "== fuzz runs (${seconds} s per target, two at a time) ==" >&2
status=0
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pids=()
  for t in "${targets[@]:i:2}"; do
    run_target "$t" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
done
exit "$status"
