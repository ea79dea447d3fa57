#pragma once
// Range images as PNG for people: the 8-bit image with the detection (green) and the candidates
// still waiting for confirmation (yellow) drawn on it (uavtrack/detect/detection_picture.hpp).

#include <optional>
#include <string>
#include <vector>

#include "uavtrack/detect/detection.hpp"
#include "uavtrack/detect/range_image.hpp"

namespace uavtrack::detect_cli {

// Writes path; false (with error set) when the file cannot be written or the OpenCV module that
// draws the picture does not load.
bool write_detection_png(const std::string& path, const detect::RangeImage& image,
                         const std::optional<detect::Detection>& detection,
                         const std::vector<detect::Detection>& candidates, std::string& error);

}  // namespace uavtrack::detect_cli
