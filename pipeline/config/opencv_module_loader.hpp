#pragma once
// Loads the OpenCV module (uavtrack/detect/opencv_module.hpp) once per process, on first use.

#include <filesystem>
#include <string>
#include <vector>

#include "uavtrack/detect/opencv_module.hpp"

namespace uavtrack::config {

// The module, or nullptr with the reason in `error` (every place tried, and why it failed). It
// is looked for in $UAVTRACK_MODULE_DIR when that is set; otherwise in ../lib/uavtrack beside the
// executable (a build tree), then in the directory it is installed to. Thread-safe; the module
// stays loaded until the process ends.
const detect::OpenCvModule* opencv_module(std::string& error);

// The first of `dirs` that holds a module of this build's types, loaded (not cached: each call
// loads it again); nullptr with every place tried, and why, in `error`.
const detect::OpenCvModule* load_opencv_module(const std::vector<std::filesystem::path>& dirs,
                                               std::string& error);

}  // namespace uavtrack::config
