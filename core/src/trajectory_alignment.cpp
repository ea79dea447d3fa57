#include "uavtrack/core/trajectory_alignment.hpp"

#include <cmath>
#include <limits>

namespace uavtrack::core {

std::vector<TimedPosition> transform_truth(std::span<const TimedPosition> truth, TimeNs offset_ns,
                                           const RigidTransform& t) {
  std::vector<TimedPosition> out;
  out.reserve(truth.size());
  for (const TimedPosition& p : truth) out.push_back({p.t_ns + offset_ns, t.apply(p.p)});
  return out;
}

std::optional<RigidFit> fit_truth_to_estimates(std::span<const TimedPosition> estimates,
                                               std::span<const TimedPosition> truth,
                                               TimeNs offset_ns) {
  std::vector<Eigen::Vector3d> from, to;
  from.reserve(estimates.size());
  to.reserve(estimates.size());
  for (const TimedPosition& e : estimates) {
    // The truth at the estimate's time on the truth's own clock.
    if (const auto w = interpolate(truth, e.t_ns - offset_ns)) {
      from.push_back(*w);
      to.push_back(e.p);
    }
  }
  return fit_rigid(from, to);
}

std::optional<TimeNs> estimate_clock_offset(std::span<const TimedPosition> estimates,
                                            std::span<const TimedPosition> truth,
                                            const OffsetSearch& s) {
  const auto cost = [&](TimeNs offset) {
    const auto f = fit_truth_to_estimates(estimates, truth, offset);
    return f ? f->rms_residual_m : std::numeric_limits<double>::infinity();
  };
  return minimise_over_offset(cost, s);
}

std::optional<TimeNs> minimise_over_offset(const std::function<double(TimeNs)>& cost,
                                           const OffsetSearch& s) {
  TimeNs best = s.guess_ns;
  double best_cost = std::numeric_limits<double>::infinity();
  for (TimeNs o = s.guess_ns - s.half_width_ns; o <= s.guess_ns + s.half_width_ns;
       o += s.coarse_step_ns) {
    const double c = cost(o);
    if (c < best_cost) {
      best_cost = c;
      best = o;
    }
  }
  if (!std::isfinite(best_cost)) return std::nullopt;
  // Golden-section search in the grid cell on either side of the best grid point.
  double a = static_cast<double>(best - s.coarse_step_ns);
  double b = static_cast<double>(best + s.coarse_step_ns);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = cost(static_cast<TimeNs>(std::llround(c)));
  double fd = cost(static_cast<TimeNs>(std::llround(d)));
  while (b - a > static_cast<double>(s.resolution_ns)) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = cost(static_cast<TimeNs>(std::llround(c)));
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = cost(static_cast<TimeNs>(std::llround(d)));
    }
  }
  const TimeNs refined = static_cast<TimeNs>(std::llround(0.5 * (a + b)));
  return cost(refined) <= best_cost ? refined : best;
}

}  // namespace uavtrack::core
