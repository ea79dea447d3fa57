#!/usr/bin/env bash
# The demo command: installs the dependencies, builds uavtrack, and replays a bundled capture
# through the whole pipeline (decoder, ring, scan assembly, dual tracker), printing the tracking
# result and its error against the capture's ground truth.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target uavtrack

mkdir -p build/demo
exec build/release/daemon/uavtrack replay pcap_samples/circle.pcap \
  --init 14,0,1.5 --truth pcap_samples/circle.gt.tum \
  --out build/demo/circle.tum --csv build/demo/circle.csv
