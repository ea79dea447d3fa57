#include "uavtrack/core/config_error.hpp"

#include <cmath>
#include <sstream>

namespace uavtrack::core {

std::string ConfigError::message() const {
  return parameter + " = " + value + " is out of range; allowed: " + allowed;
}

namespace {
template <typename T>
std::string text(T v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// "[lo, hi]" and a suffix, streamed: GCC 12 reports a false -Wrestrict on "[" + std::string.
template <typename T>
std::string interval(T lo, T hi, const char* suffix = "") {
  std::ostringstream out;
  out << '[' << lo << ", " << hi << ']' << suffix;
  return out.str();
}
}  // namespace

void check_range(ConfigErrors& errors, const std::string& parameter, double value, double lo,
                 double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  errors.push_back({parameter, interval(lo, hi), text(value)});
}

void check_range(ConfigErrors& errors, const std::string& parameter, int value, int lo, int hi) {
  if (value >= lo && value <= hi) return;
  errors.push_back({parameter, interval(lo, hi, " (integer)"), text(value)});
}

std::string describe(const ConfigErrors& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.message();
  }
  return out;
}

}  // namespace uavtrack::core
