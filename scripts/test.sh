#!/usr/bin/env bash
# The test command: installs the dependencies, then builds and runs the whole test suite twice,
# once optimised and once under AddressSanitizer + UndefinedBehaviorSanitizer.
# Usage: scripts/test.sh [release|asan ...]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(release asan)
jobs=$(nproc 2>/dev/null || echo 2)

for preset in "${presets[@]}"; do
  echo "=== ${preset}: configure and build"
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "${jobs}"
  echo "=== ${preset}: test"
  ctest --preset "${preset}" -j "${jobs}"
done
