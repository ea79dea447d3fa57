#include "uavtrack/core/scan_assembler.hpp"

namespace uavtrack::core {

ConfigErrors validate(const ScanAssemblerConfig& c) {
  ConfigErrors e;
  check_range(e, "scan.period_ns", static_cast<double>(c.period_ns), 1e5, 1e9);
  check_range(e, "scan.max_gap_scans", c.max_gap_scans, 0, 100000);
  return e;
}

ScanAssembler::ScanAssembler(const ScanAssemblerConfig& config) : c_(config) {
  open_.reserve(4096);
}

TimeNs ScanAssembler::period_start(TimeNs t) const {
  const TimeNs q = t / c_.period_ns;
  return (t % c_.period_ns < 0 ? q - 1 : q) * c_.period_ns;  // floor, also for negative times
}

}  // namespace uavtrack::core
