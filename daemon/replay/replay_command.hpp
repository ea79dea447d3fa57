#pragma once
// Registers `uavtrack replay FILE` on the command line.

#include <CLI/CLI.hpp>

namespace uavtrack::replay {

void add_replay_command(CLI::App& app);

}  // namespace uavtrack::replay
