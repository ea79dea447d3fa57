#pragma once
// Registers `uavtrack calibrate CAPTURE --truth GT.tum`: replays a capture with ground truth in the
// sensor frame, fits the body-centre offsets of the estimates (along the line of sight and
// upwards) with the clock offset between sensor and truth, and prints the keys to set.

#include <CLI/CLI.hpp>

namespace uavtrack::eval {

void add_calibrate_command(CLI::App& app);

}  // namespace uavtrack::eval
