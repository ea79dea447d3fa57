#pragma once
// Registers `uavtrack info FILE`: what a recording of any kind holds.

#include <CLI/CLI.hpp>

namespace uavtrack::info {

void add_info_command(CLI::App& app);

}  // namespace uavtrack::info
