#include "uavtrack/detect/detection_picture.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace uavtrack::detect {

Picture draw_detections(const RangeImage& image, const std::optional<Detection>& detection,
                        const std::vector<Detection>& candidates) {
  const Raster<std::uint8_t>& grey = image.image();
  Picture picture(grey.height(), grey.width());
  // OpenCV draws into the picture's own pixels: a header, no copy.
  cv::Mat bgr(picture.height(), picture.width(), CV_8UC3, picture.data());
  cv::cvtColor(
      cv::Mat(grey.height(), grey.width(), CV_8UC1, const_cast<std::uint8_t*>(grey.data())), bgr,
      cv::COLOR_GRAY2BGR);
  const auto draw = [&bgr](const Detection& d, const cv::Scalar& colour) {
    // A margin, so that a box of a few pixels stays visible.
    const cv::Rect r(d.box.rect.x - 3, d.box.rect.y - 3, d.box.rect.width + 6,
                     d.box.rect.height + 6);
    cv::rectangle(bgr, r, colour, 1);
    char text[96];
    std::snprintf(text, sizeof text, "%.1f m, %d pts", d.range_m, d.cluster_points);
    cv::putText(bgr, text, cv::Point(r.x, std::max(10, r.y - 4)), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                colour, 1);
  };
  for (const auto& c : candidates) draw(c, cv::Scalar(0, 220, 255));
  if (detection) draw(*detection, cv::Scalar(0, 255, 0));
  return picture;
}

}  // namespace uavtrack::detect
