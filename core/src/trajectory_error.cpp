#include "uavtrack/core/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavtrack::core {

std::optional<Eigen::Vector3d> interpolate(std::span<const TimedPosition> truth, TimeNs t) {
  if (truth.empty() || t < truth.front().t_ns || t > truth.back().t_ns) return std::nullopt;
  const auto after = std::lower_bound(truth.begin(), truth.end(), t,
                                      [](const TimedPosition& a, TimeNs v) { return a.t_ns < v; });
  if (after->t_ns == t || after == truth.begin()) return after->p;
  const auto before = after - 1;
  const double f =
      static_cast<double>(t - before->t_ns) / static_cast<double>(after->t_ns - before->t_ns);
  return Eigen::Vector3d(before->p + f * (after->p - before->p));
}

std::string describe(const ErrorRule& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "N/A: an error above %.2f m (diverged) or states for less than %.0f%% of the "
                "ground truth's span (incomplete)",
                r.divergence_m, 100.0 * r.min_completeness);
  return buf;
}

Eigen::Matrix3d line_of_sight_axes(const Eigen::Vector3d& p) {
  const double range = p.norm();
  const Eigen::Vector3d radial =
      range > 1e-9 ? Eigen::Vector3d(p / range) : Eigen::Vector3d::UnitX();
  Eigen::Vector3d tangential = Eigen::Vector3d::UnitZ().cross(radial);
  // Straight above or below the sensor: any horizontal axis is tangential.
  tangential = tangential.norm() > 1e-9 ? tangential.normalized() : Eigen::Vector3d::UnitY();
  Eigen::Matrix3d axes;
  axes.row(0) = radial;
  axes.row(1) = tangential;
  axes.row(2) = radial.cross(tangential);
  return axes;
}

TrackError evaluate(std::span<const TimedPosition> estimate, std::span<const TimedPosition> truth,
                    const ErrorRule& rule) {
  TrackError e;
  double sum2 = 0.0;
  Eigen::Vector3d sum_c = Eigen::Vector3d::Zero(), sum_c2 = Eigen::Vector3d::Zero();
  for (const TimedPosition& s : estimate) {
    const auto g = interpolate(truth, s.t_ns);
    if (!g) continue;
    const double err = (s.p - *g).norm();
    sum2 += err * err;
    const Eigen::Vector3d c = line_of_sight_axes(*g) * (s.p - *g);
    sum_c += c;
    sum_c2 += c.cwiseProduct(c);
    e.max_error_m = std::max(e.max_error_m, std::isfinite(err) ? err : 1e300);
    ++e.matched;
  }
  if (e.matched > 0) {
    const double n = static_cast<double>(e.matched);
    e.rmse_m = std::sqrt(sum2 / n);
    e.components.mean = sum_c / n;
    e.components.rms = (sum_c2 / n).cwiseSqrt();
  }
  const double span_s = truth.size() < 2 ? 0.0 : to_seconds(truth.back().t_ns - truth.front().t_ns);
  const double expected = std::max(1.0, std::floor(span_s / rule.state_period_s));
  e.completeness = std::min(1.0, static_cast<double>(e.matched) / expected);
  e.diverged = e.max_error_m > rule.divergence_m;
  e.incomplete = e.completeness < rule.min_completeness;
  return e;
}

}  // namespace uavtrack::core
