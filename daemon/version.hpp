#pragma once

#include <string>

namespace uavtrack {

// "uavtrack 0.1.0 (commit 0123456789ab)": the project's version from CMake and the commit the
// binary was built from ("unknown" outside a git checkout).
std::string version_line();

}  // namespace uavtrack
