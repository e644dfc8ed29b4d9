#!/usr/bin/env bash
# The MoonBoard benchmark sweep: imports the 262 MoonBoard 2016 problems
# (walls/moonboard2016/) into build/moonboard/walls/, sweeps them (sweeps/moonboard.yaml)
# into OUT/sweep/ and writes its report (OUT/sweep/report.html, with the grade section).
# Usage: scripts/moonboard.sh [OUT] (default: out/moonboard). A second run keeps the
# first in OUT/sweep/previous-<time>/ and compares against it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/out/moonboard}")"
cd "$root"
bash scripts/install-deps.sh

build=build/release
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"

# Re-importing rewrites nothing that has not changed (--force: the files are ours).
mkdir -p build/moonboard/walls
"$build/cli/climb" walls import moonboard --holds walls/moonboard2016/holds_moonboard2016.csv \
  --problems walls/moonboard2016/problems_moonboard2016.csv --out build/moonboard/walls --force

sweep_flags=()
if [ -e "$out/sweep/runs.csv" ]; then sweep_flags+=(--force); fi
set +e
"$build/cli/climb" sweep sweeps/moonboard.yaml --out "$out/sweep" -j "$(nproc)" "${sweep_flags[@]}"
sweep_status=$?
set -e
if [ "$sweep_status" -ne 0 ] && [ "$sweep_status" -ne 3 ]; then
  echo "moonboard: the sweep failed (exit $sweep_status)" >&2
  exit "$sweep_status"
fi
previous="$(ls -d "$out/sweep"/previous-* 2>/dev/null | sort | tail -n 1 || true)"
if [ -n "$previous" ] && [ -e "$previous/runs.csv" ]; then
  set +e
  "$build/cli/climb" compare "$previous" "$out/sweep"
  set -e
fi
"$build/cli/climb" report "$out/sweep"
echo "moonboard: results in $out/sweep (runs.csv; open $out/sweep/report.html)" >&2
exit "$sweep_status"
