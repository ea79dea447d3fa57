// uavtrack: one program, one subcommand per job.

#include <CLI/CLI.hpp>
#include <string_view>

#include "calibrate_command.hpp"
#include "daemon_signals.hpp"
#include "detect_command.hpp"
#include "driver_commands.hpp"
#include "eval_command.hpp"
#include "info_command.hpp"
#include "memory_policy.hpp"
#include "record_command.hpp"
#include "replay_command.hpp"
#include "run_command.hpp"
#include "sim_command.hpp"
#include "version.hpp"
#include "watch_command.hpp"

namespace {
// The daemon's signal mask, before anything else of the process runs: the shared libraries'
// initialisers run after the functions in .preinit_array, and a SIGTERM from the service manager
// meanwhile must wait for the main loop rather than kill a process half set up.
void block_daemon_signals_first(int argc, char** argv, char** /*envp*/) {
  if (argc > 1 && std::string_view(argv[1]) == "run") uavtrack::run::block_daemon_signals();
}
[[gnu::section(".preinit_array"),
  gnu::used]] void (*const kBlockSignalsFirst)(int, char**, char**) = &block_daemon_signals_first;
}  // namespace

int main(int argc, char** argv) {
  uavtrack::config::keep_freed_memory();
  CLI::App app{"uavtrack: track a UAV with a Livox Horizon and broadcast its state over LCM"};
  app.set_version_flag("--version", uavtrack::version_line());
  app.require_subcommand(1);

  uavtrack::run::add_run_command(app);
  uavtrack::replay::add_replay_command(app);
  uavtrack::capture::add_sim_command(app);
  uavtrack::eval::add_eval_command(app);
  uavtrack::eval::add_calibrate_command(app);
  uavtrack::live::add_record_command(app);
  uavtrack::detect_cli::add_detect_command(app);
  uavtrack::info::add_info_command(app);
  uavtrack::watch::add_watch_command(app);

  uavtrack::daemon::DiscoverArgs discover_args;
  CLI::App* discover = uavtrack::daemon::add_discover_command(app, discover_args);
  uavtrack::daemon::EmulateArgs emulate_args;
  CLI::App* emulate = uavtrack::daemon::add_emulate_command(app, emulate_args);

  CLI11_PARSE(app, argc, argv);

  if (*discover) return uavtrack::daemon::run_discover(discover_args);
  if (*emulate) return uavtrack::daemon::run_emulate(emulate_args);
  return 0;
}
