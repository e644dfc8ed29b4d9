#!/usr/bin/env bash
# The test command: installs dependencies, builds, and runs the whole test suite
# twice, once in a normal release build and once under AddressSanitizer and
# UndefinedBehaviorSanitizer, then fuzzes the file readers for a bounded time
# (scripts/fuzz.sh). Build trees: build/release, build/asan and build/fuzz.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/install-deps.sh

jobs="$(nproc)"
run_suite() {  # name, ctest exclusion regex ("" none), extra cmake flags...
  local name="$1" exclude="$2"; shift 2
  echo "== $name build ==" >&2
  cmake -S . -B "build/$name" -G Ninja "$@" >/dev/null
  cmake --build "build/$name" -j "$jobs"
  echo "== $name tests ==" >&2
  ctest --test-dir "build/$name" --output-on-failure -j "$jobs" ${exclude:+-E "$exclude"}
}

run_suite release "" -DCMAKE_BUILD_TYPE=Release
# Under the sanitizers, the end-to-end tests that re-run whole sweeps or long climbs
# through code the other tests already cover (they take 3-10x longer there: over
# half of CI's time at 5150763) run in the release suite only; every unit,
# derivative, parser, results-folder and single-climb test runs in both.
asan_skip='ClimbCli\.SameSweepGivesTheSameCsvWithOneOrTwoJobs|ClimbCli\.ResumeAfterAKilledSweep|IpoptClimbing\.ClosedLoop'
asan_skip+='|Report\.ReducedDefaultSweep|Compare\.(DegradedCopy|SolveTimeRegression|RunsOnOneSide|MatchesByColumns|CommandLine|WithoutSolveTimes|LostSupport|FloorViolated)'
asan_skip+='|CgmresClimbing\.ClimbsTheGridWall|NloptClosedLoop|Planner\.GridWallIsClimbable'
asan_skip+='|ClimbCli\.DisturbedRunsGiveTheSameCsvWithOneOrTwoJobs|ClosedLoop\.LagAwareController'
# -g1 (line tables: enough for the sanitizers' stack traces) instead of -g: full
# debug info of the Eigen-heavy test files made one of them compile 2.7x slower and
# use 1.5x the memory (test_sqp.cpp, 446 s against 167 s on this loaded machine).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
run_suite asan "$asan_skip" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLIMB_SANITIZE=ON -DCLIMB_BENCHMARKS=OFF \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"

# The readers of files from outside (walls, sweeps, robot files, results folders) under
# libFuzzer, from their seed corpora (tests/fuzz/corpus/): a small build of their sources
# alone, then CLIMB_FUZZ_SECONDS (20) per target, two at a time. A crash, hang or
# out-of-memory input fails the run (scripts/fuzz.sh says what to do with it).
bash scripts/fuzz.sh
