#pragma once
// Micro-benchmark of the data-packet decoder on Horizon single-return packets.

#include <cstddef>

namespace uavtrack::driver::bench {

struct DecodeBenchResult {
  std::size_t packets = 0;  // packets decoded
  std::size_t points = 0;   // points written
  double seconds = 0.0;     // wall time of the decode loop
  double packets_per_second = 0.0;
  double ns_per_packet = 0.0;
  std::size_t checksum = 0;  // depends on every decoded point; keeps the loop honest
};

// Decodes `packets` type-2 packets (96 points each, from a small rotating set of distinct
// packets) into a fixed point array and times the loop with a steady clock.
DecodeBenchResult bench_decode(std::size_t packets = 200'000);

// Shorthand for bench_decode(packets).packets_per_second.
double bench_decode_packets_per_second(std::size_t packets = 200'000);

}  // namespace uavtrack::driver::bench
