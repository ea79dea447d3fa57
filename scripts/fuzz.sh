#!/usr/bin/env bash
# Builds the libFuzzer targets (clang) and runs each for FUZZ_SECONDS (default 15: the short run of
# the test command; set e.g. FUZZ_SECONDS=3600 for a long run). A crash fails the script and leaves
# the reproducer in build/fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-15}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

out=build/fuzz/findings
mkdir -p "$out"
for target in control_frame data_packet capture; do
  bin=$(find build/fuzz/fuzz -name "uavtrack_fuzz_${target}" -type f | head -n 1)
  corpus=build/fuzz/corpus/${target}
  mkdir -p "$corpus"
  seeds=()
  [ "$target" = capture ] && seeds=(fuzz/pcap/corpus)
  echo "=== fuzz ${target}: ${seconds} s"
  "$bin" -max_total_time="$seconds" -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="$out/${target}-" "$corpus" "${seeds[@]}" 2>&1 | tail -n 3
done
echo "fuzz: no crash in ${seconds} s per target"
