#!/usr/bin/env bash
# The test command: installs dependencies, builds, and runs the whole test suite
# twice, once in a normal release build and once under AddressSanitizer and
# UndefinedBehaviorSanitizer. Build trees: build/release and build/asan.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh

jobs="$(nproc)"
run_suite() {  # name, extra cmake flags...
  local name="$1"; shift
  echo "== $name build ==" >&2
  cmake -S . -B "build/$name" -G Ninja "$@" >/dev/null
  cmake --build "build/$name" -j "$jobs"
  echo "== $name tests ==" >&2
  ctest --test-dir "build/$name" --output-on-failure -j "$jobs"
}

run_suite release -DCMAKE_BUILD_TYPE=Release
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  run_suite asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLIMB_SANITIZE=ON
