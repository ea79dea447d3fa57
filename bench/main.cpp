// uavtrack-bench: the benchmarks, in a program of their own so that the `uavtrack` users install
// carries neither the allocation counter (it replaces the global operator new) nor the KD-tree
// reference tracker.

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "memory_policy.hpp"

int main(int argc, char** argv) {
  uavtrack::config::keep_freed_memory();  // as uavtrack does: the figures are the product's
  CLI::App app{"uavtrack-bench: benchmarks of uavtrack that print figures"};
  app.require_subcommand(1);
  uavtrack::bench::add_bench_commands(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
