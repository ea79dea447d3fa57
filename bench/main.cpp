// uavtrack-bench: the benchmarks, in a program of their own so that the `uavtrack` users install
// carries neither the allocation counter (it replaces the global operator new) nor the KD-tree
// reference tracker.

#include <CLI/CLI.hpp>

#include "bench_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"uavtrack-bench: benchmarks of uavtrack that print figures"};
  app.require_subcommand(1);
  uavtrack::bench::add_bench_commands(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
