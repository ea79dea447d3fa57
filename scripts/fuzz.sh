#!/usr/bin/env bash
# Builds the libFuzzer targets (clang) and runs each for FUZZ_SECONDS (default 15: the short run of
# the test command; set e.g. FUZZ_SECONDS=3600 for a long run). FUZZ_SEED (default 1) makes the
# short run repeat the same inputs; FUZZ_SEED=0 lets libFuzzer pick a new one. A crash prints the
# sanitizer's report, fails the script and leaves the reproducer in build/fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-15}"
seed="${FUZZ_SEED:-1}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

out=build/fuzz/findings
mkdir -p "$out"
for target in control_frame data_packet capture command recording; do
  bin=$(find build/fuzz/fuzz -name "uavtrack_fuzz_${target}" -type f | head -n 1)
  corpus=build/fuzz/corpus/${target}
  mkdir -p "$corpus"
  seeds=()
  [ "$target" = capture ] && seeds=(fuzz/pcap/corpus)
  [ "$target" = command ] && seeds=(fuzz/lcm/corpus)
  [ "$target" = recording ] && seeds=(fuzz/recording/corpus)
  max_len=8192
  [ "$target" = recording ] && max_len=16384  # a bag's header record alone is 4 KiB
  log="$out/${target}.log"
  echo "=== fuzz ${target}: ${seconds} s, seed ${seed}"
  if ! "$bin" -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 -seed="$seed" \
    -artifact_prefix="$out/${target}-" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    # The report runs from the sanitizer's first line to the name of the reproducer.
    sed -n '/ERROR: \|runtime error: \|==[0-9]*==/,/Test unit written/p' "$log"
    echo "fuzz ${target}: crashed (whole log: ${log})" >&2
    exit 1
  fi
  tail -n 3 "$log"
done
echo "fuzz: no crash in ${seconds} s per target"
