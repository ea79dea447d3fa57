#pragma once
// Validation of the plain configuration structs: every rejection names the parameter and its range.

#include <string>
#include <vector>

namespace uavtrack::core {

struct ConfigError {
  std::string parameter;  // e.g. "ast.max_scans"
  std::string allowed;    // e.g. "[1, 50]"
  std::string value;      // the rejected value as text
  std::string message() const;
};

using ConfigErrors = std::vector<ConfigError>;

// Appends an error when value is outside [lo, hi] (or not finite).
void check_range(ConfigErrors& errors, const std::string& parameter, double value, double lo,
                 double hi);
void check_range(ConfigErrors& errors, const std::string& parameter, int value, int lo, int hi);

// Joins the messages of errors, one per line ("" when there are none).
std::string describe(const ConfigErrors& errors);

}  // namespace uavtrack::core
