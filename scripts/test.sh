#!/usr/bin/env bash
# The test command: installs the dependencies, then builds and runs the whole test suite twice,
# once optimised and once under AddressSanitizer + UndefinedBehaviorSanitizer, and gives each
# libFuzzer target a short run (scripts/fuzz.sh; FUZZ_SECONDS sets its length). First it checks
# that no folder links a higher one (scripts/check_layers.py).
# Usage: scripts/test.sh [release|asan|fuzz ...]   (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
# The folders' direction (README.md, Layout): no target links one in a higher folder.
/usr/bin/python3 scripts/check_layers.py

presets=("$@")
# The fuzz run goes first so that the output ends with the test runner's summary.
[ ${#presets[@]} -gt 0 ] || presets=(fuzz release asan)
jobs=$(nproc 2>/dev/null || echo 2)

for preset in "${presets[@]}"; do
  if [ "$preset" = fuzz ]; then
    bash scripts/fuzz.sh
    continue
  fi
  echo "=== ${preset}: configure and build"
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}"
  echo "=== ${preset}: test"
  ctest --preset "${preset}" -j "${jobs}"
done
