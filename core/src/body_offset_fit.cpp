#include "uavtrack/core/body_offset_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "uavtrack/core/trajectory_alignment.hpp"

namespace uavtrack::core {

namespace {

struct Solved {
  double radial = 0.0, vertical = 0.0, sse = 0.0;
  std::size_t n = 0;
};

// The offsets of least squares at one clock offset (the estimates' inliers only).
Solved solve(std::span<const TimedPosition> est, std::span<const TimedPosition> truth, TimeNs dt,
             double outlier_m, bool fit) {
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double dd = 0.0;
  Solved s;
  for (const TimedPosition& e : est) {
    const auto g = interpolate(truth, e.t_ns - dt);
    if (!g) continue;
    const Eigen::Vector3d d = *g - e.p;
    if (!(d.norm() <= outlier_m)) continue;
    const double range = e.p.norm();
    const Eigen::Vector3d u =
        range > 1e-6 ? Eigen::Vector3d(e.p / range) : Eigen::Vector3d::UnitX();
    A(0, 0) += 1.0;
    A(0, 1) += u.z();
    A(1, 1) += 1.0;
    b(0) += d.dot(u);
    b(1) += d.z();
    dd += d.squaredNorm();
    ++s.n;
  }
  A(1, 0) = A(0, 1);
  if (s.n == 0) return s;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  if (fit && std::abs(A.determinant()) > 1e-9) x = A.ldlt().solve(b);
  s.radial = x(0);
  s.vertical = x(1);
  // |d - X x|^2 = d.d - 2 x.b + x.A x
  s.sse = std::max(0.0, dd - 2.0 * x.dot(b) + x.dot(A * x));
  return s;
}

}  // namespace

std::optional<BodyOffsetFit> fit_body_offset(std::span<const TimedPosition> estimates,
                                             std::span<const TimedPosition> truth,
                                             const BodyOffsetFitConfig& c) {
  const Solved none = solve(estimates, truth, 0, c.outlier_m, false);
  if (none.n < 10) return std::nullopt;
  const auto max_ns = static_cast<TimeNs>(c.max_time_offset_s * 1e9);
  // Mean squared error per estimate used: the inliers change a little with the clock offset.
  const auto score = [](const Solved& s) { return s.n > 0 ? s.sse / s.n : 1e300; };
  OffsetSearch search;
  search.half_width_ns = max_ns;
  search.coarse_step_ns = 2'000'000;
  search.resolution_ns = 100'000;
  const auto cost = [&](TimeNs dt) {
    const Solved s = solve(estimates, truth, dt, c.outlier_m, true);
    return s.n >= 10 ? score(s) : std::numeric_limits<double>::infinity();
  };
  TimeNs best_dt = minimise_over_offset(cost, search).value_or(0);
  if (!(cost(best_dt) < cost(0))) best_dt = 0;  // never worse than no clock offset
  const Solved best = solve(estimates, truth, best_dt, c.outlier_m, true);
  BodyOffsetFit f;
  f.radial_m = best.radial;
  f.vertical_m = best.vertical;
  f.time_offset_ns = best_dt;
  f.states = best.n;
  f.rmse_before_m = std::sqrt(score(none));
  f.rmse_after_m = std::sqrt(score(best));
  return f;
}

}  // namespace uavtrack::core
