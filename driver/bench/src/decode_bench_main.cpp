// Runs the data-packet decode benchmark and prints its figures.

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "uavtrack/driver/bench/decode_bench.hpp"

int main(int argc, char** argv) {
  std::size_t packets = 1'000'000;
  if (argc > 1) packets = std::strtoull(argv[1], nullptr, 10);
  if (packets == 0) {
    std::fprintf(stderr, "usage: %s [packets > 0]\n", argv[0]);
    return 2;
  }
  try {
    const auto r = uavtrack::driver::bench::bench_decode(packets);
    std::printf("decoded %zu type-2 packets (%zu points) in %.3f s\n", r.packets, r.points,
                r.seconds);
    std::printf("%.1f ns/packet, %.0f packets/s, %.1f Mpoints/s (checksum %zu)\n", r.ns_per_packet,
                r.packets_per_second, static_cast<double>(r.points) / r.seconds * 1e-6, r.checksum);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
