#pragma once
// A recording's points (any kind) as scans, the way the tracker thread cuts them (decode, assemble
// by sensor time), for offline tools.

#include <functional>
#include <string>

#include "uavtrack/core/scan.hpp"
#include "uavtrack/core/scan_assembler.hpp"

namespace uavtrack::pipeline {

// Calls on_scan for every scan; returns "" or the recording's error.
std::string for_each_scan(const std::string& capture, const core::ScanAssemblerConfig& scan,
                          const std::function<void(const core::ScanView&)>& on_scan,
                          const std::string& topic = {});

}  // namespace uavtrack::pipeline
