#pragma once
// Registers `uavtrack bench tracker|replay|decode`: benchmarks that print figures.

#include <CLI/CLI.hpp>

namespace uavtrack::bench {

void add_bench_command(CLI::App& app);

}  // namespace uavtrack::bench
