#pragma once
// Registers `uavtrack run`: the daemon on the vehicle. The device session feeds the tracking
// pipeline; states go out over LCM every scan, the status at 1 Hz; commands come in over LCM;
// systemd hears READY, STATUS and watchdog pings.

#include <CLI/CLI.hpp>

namespace uavtrack::run {

void add_run_command(CLI::App& app);

}  // namespace uavtrack::run
