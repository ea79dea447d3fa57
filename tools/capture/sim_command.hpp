#pragma once
// Registers `uavtrack sim`: writes a synthetic scenario as a Horizon capture with ground truth.

#include <CLI/CLI.hpp>

namespace uavtrack::capture {

void add_sim_command(CLI::App& app);

}  // namespace uavtrack::capture
