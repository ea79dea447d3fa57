#pragma once
// Range images for people: the 8-bit image in grey with the detection (green) and the candidates
// still waiting for confirmation (yellow) boxed and labelled with range and cluster size.

#include <optional>
#include <vector>

#include "uavtrack/detect/detection.hpp"
#include "uavtrack/detect/picture.hpp"
#include "uavtrack/detect/range_image.hpp"

namespace uavtrack::detect {

// image: built with its pixels.
Picture draw_detections(const RangeImage& image, const std::optional<Detection>& detection,
                        const std::vector<Detection>& candidates);

}  // namespace uavtrack::detect
