#pragma once
// The interface every detector implements: range image (with its integrated points) in, at most
// one 3D detection out. Implementations are pure (no I/O, threads, clocks, logging) and
// deterministic: the same images in the same order give the same answers, live or in replay.

#include <optional>
#include <string_view>

#include "uavtrack/core/static_scene.hpp"
#include "uavtrack/detect/detection.hpp"
#include "uavtrack/detect/range_image.hpp"

namespace uavtrack::detect {

class Detector {
 public:
  virtual ~Detector() = default;
  // image.points() are the integrated points it was built from. A stateful detector (its own
  // static scene) may learn from every image it is given.
  virtual std::optional<Detection> detect(const RangeImage& image) = 0;
  virtual std::string_view name() const = 0;
  // What of the range image it reads; the detection stage builds no more. Pixels unless a
  // detector says it reads only the points.
  virtual RangeImageContent reads() const { return RangeImageContent::pixels; }
  // The static scene the tracker learns, shared with a detector that uses one (it must outlive
  // the detector's use); nullptr: the detector learns its own from the images, if it needs one.
  virtual void use_static_scene(const core::StaticScene* /*scene*/) {}
};

}  // namespace uavtrack::detect
