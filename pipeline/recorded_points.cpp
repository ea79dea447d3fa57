#include "recorded_points.hpp"

namespace uavtrack::pipeline {

bool RecordedPoints::next(std::span<const core::Point>& points) {
  while (source_.next(item_)) {
    if (item_.kind == recording::RecordedItem::Kind::points) {
      points = item_.points;
      return true;
    }
    if (!decoder_.decode(item_.datagram, block_)) continue;
    points = std::span<const core::Point>(block_.points.data(), block_.count);
    return true;
  }
  return false;
}

}  // namespace uavtrack::pipeline
