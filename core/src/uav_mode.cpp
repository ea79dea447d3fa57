#include "uavtrack/core/uav_mode.hpp"

#include <limits>

namespace uavtrack::core {

UavModeResult uav_mode(std::span<const GatheredPoint> points, const Eigen::Vector3d& centre,
                       double kernel_radius_m, int max_iterations) {
  UavModeResult r;
  r.mean = WeightedMean(centre);
  if (points.empty()) return r;
  const float r2 = static_cast<float>(kernel_radius_m * kernel_radius_m);
  // The weighted sum of the points inside the kernel at `at`, and how many there are.
  Eigen::Vector3f sum;
  float w = 0.0F;
  const auto kernel_sum = [&](const Eigen::Vector3f& at) {
    sum.setZero();
    w = 0.0F;
    int inside = 0;
    for (const GatheredPoint& g : points)
      if ((g.offset - at).squaredNorm() <= r2) {
        sum += g.weight * g.offset;
        w += g.weight;
        ++inside;
      }
    return inside;
  };
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  if (kernel_sum(c) == 0) {
    // Nothing inside the kernel at the prediction: start at the point nearest to it.
    float best = std::numeric_limits<float>::infinity();
    for (const GatheredPoint& g : points)
      if (g.offset.squaredNorm() < best) {
        best = g.offset.squaredNorm();
        c = g.offset;
      }
    r.started_at_nearest = true;
    kernel_sum(c);
  }
  // Mean shift: the kernel moves to the weighted mean of the points inside it (the sum at the
  // start is the first iteration's).
  const float tolerance2 = 1e-6F;  // 1 mm
  for (int it = 0; it < max_iterations; ++it) {
    if (it > 0) kernel_sum(c);
    ++r.iterations;
    if (!(w > 0.0F)) break;
    const Eigen::Vector3f next = sum / w;
    const bool settled = (next - c).squaredNorm() < tolerance2;
    c = next;
    if (settled) break;
  }
  r.offset = c.cast<double>();
  for (const GatheredPoint& g : points)
    if ((g.offset - c).squaredNorm() <= r2) r.mean.add(g.point, g.weight, g.age_s);
  return r;
}

}  // namespace uavtrack::core
