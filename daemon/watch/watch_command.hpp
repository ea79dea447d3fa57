#pragma once
// `uavtrack watch`: the daemon's states and status in the terminal, one line per second, for a
// user without lcm-spy.

#include <CLI/CLI.hpp>

namespace uavtrack::watch {

void add_watch_command(CLI::App& app);

}  // namespace uavtrack::watch
