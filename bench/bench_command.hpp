#pragma once
// Registers the benchmarks of `uavtrack-bench` (tracker, replay, bag, decode, pipeline, detect):
// they print figures and never assert timings.

#include <CLI/CLI.hpp>

namespace uavtrack::bench {

void add_bench_commands(CLI::App& app);

}  // namespace uavtrack::bench
