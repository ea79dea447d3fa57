#include "detect_images.hpp"

#include "opencv_module_loader.hpp"
#include "png_file.hpp"

namespace uavtrack::detect_cli {

bool write_detection_png(const std::string& path, const detect::RangeImage& image,
                         const std::optional<detect::Detection>& detection,
                         const std::vector<detect::Detection>& candidates, std::string& error) {
  // The boxes and labels are drawn by OpenCV, in its module.
  const detect::OpenCvModule* opencv = config::opencv_module(error);
  if (!opencv) return false;
  return write_png(path, opencv->draw_detections(image, detection, candidates), error);
}

}  // namespace uavtrack::detect_cli
