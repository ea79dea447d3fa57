#pragma once
// Writes a picture as a PNG file through libpng. OpenCV's imgcodecs would do it too, but on
// Debian it links GDAL and about 120 more libraries, which would triple the daemon's memory.

#include <string>

#include "uavtrack/detect/picture.hpp"

namespace uavtrack::detect_cli {

// Returns false with the reason in error.
bool write_png(const std::string& path, const detect::Picture& picture, std::string& error);

}  // namespace uavtrack::detect_cli
