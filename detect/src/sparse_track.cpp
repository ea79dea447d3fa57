#include "uavtrack/detect/sparse_track.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "linear_motion_fit.hpp"

namespace uavtrack::detect {

namespace {
// A track must have a point this recent: it is wanted where the UAV is now, not where it was.
constexpr double kAliveS = 0.3;
constexpr int kMaxTracks = 4;
// Refinements of a hypothesis: least squares on its points, then its points again.
constexpr int kRefinements = 2;
// Hypotheses refined per track at most (newest pairs first), so that a dense cloud, where every
// pair gathers enough points, costs a bounded time; a far UAV's few points need a handful.
constexpr int kMaxRefined = 64;

struct Line {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();  // at t = 0
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d at(double t) const { return p0 + v * t; }
};

// Least squares of position against time.
Line fit(std::span<const TimedPoint> pts, std::span<const std::uint32_t> members) {
  const LinearMotionFit f = fit_linear_motion(members.size(), [&](std::size_t k, double& t) {
    t = pts[members[k]].t_s;
    return pts[members[k]].p;
  });
  Line l;
  l.v = f.v;
  l.p0 = f.p_mean - f.v * f.t_mean;
  return l;
}

// The points not yet on a track, by time, in columns: the count over all of them for every pair
// of points is the search's inner loop, a plain pass over arrays.
struct Columns {
  std::vector<double> x, y, z, t;
  std::vector<std::uint32_t> index;  // into the caller's points

  void fill(std::span<const TimedPoint> pts, std::span<const std::uint32_t> order,
            const std::vector<std::uint8_t>& used) {
    x.clear(), y.clear(), z.clear(), t.clear(), index.clear();
    for (std::uint32_t i : order) {
      if (used[i]) continue;
      x.push_back(pts[i].p.x()), y.push_back(pts[i].p.y()), z.push_back(pts[i].p.z());
      t.push_back(pts[i].t_s);
      index.push_back(i);
    }
  }
  Eigen::Vector3d at(std::size_t k) const { return {x[k], y[k], z[k]}; }
  int count_near(const Line& l, double tol) const {
    const double tol2 = tol * tol;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double dx = x[k] - (l.p0.x() + l.v.x() * t[k]);
      const double dy = y[k] - (l.p0.y() + l.v.y() * t[k]);
      const double dz = z[k] - (l.p0.z() + l.v.z() * t[k]);
      n += dx * dx + dy * dy + dz * dz <= tol2 ? 1 : 0;
    }
    return n;
  }
  // The points within tol of the line, by time, as the caller's indices.
  void near(const Line& l, double tol, std::vector<std::uint32_t>& out) const {
    out.clear();
    const double tol2 = tol * tol;
    for (std::size_t k = 0; k < t.size(); ++k)
      if ((at(k) - l.at(t[k])).squaredNorm() <= tol2) out.push_back(index[k]);
  }
};
}  // namespace

core::ConfigErrors validate(const SparseTrackConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "window_s", c.window_s, 0.0, 10.0);
  core::check_range(e, "min_points", c.min_points, 3, 10000);
  core::check_range(e, "tolerance_m", c.tolerance_m, 0.01, 5.0);
  core::check_range(e, "min_span_s", c.min_span_s, 0.01, std::max(0.01, c.window_s));
  core::check_range(e, "max_speed_mps", c.max_speed_mps, 0.1, 100.0);
  core::check_range(e, "max_points", c.max_points, c.min_points, 100000);
  return e;
}

std::vector<SparseTrack> find_sparse_tracks(std::span<const TimedPoint> pts,
                                            const SparseTrackConfig& c, const UavSizeConfig& size) {
  std::vector<SparseTrack> tracks;
  if (c.window_s <= 0.0 || static_cast<int>(pts.size()) < c.min_points) return tracks;
  // The newest max_points, by time (ties by index, so the search is deterministic).
  std::vector<std::uint32_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return pts[a].t_s < pts[b].t_s; });
  if (order.size() > static_cast<std::size_t>(c.max_points))
    order.erase(order.begin(), order.end() - c.max_points);
  std::vector<std::uint8_t> used(pts.size(), 0), on_best(pts.size(), 0);
  std::vector<std::uint32_t> members, best;
  Columns col;
  // A pair's velocity is off by its points' own scatter over their time apart, so hypotheses
  // take pairs at least half the span apart and gather points within twice the tolerance first.
  const double min_gap_s = 0.5 * c.min_span_s;
  const double loose = 2.0 * c.tolerance_m;
  for (int found = 0; found < kMaxTracks; ++found) {
    col.fill(pts, order, used);
    const std::size_t n = col.index.size();
    best.clear();
    double best_rms = 0.0;
    Line best_line;
    int refined = 0;
    for (std::size_t jb = n; jb-- > 0 && refined < kMaxRefined;) {
      if (col.t[jb] < -kAliveS) break;
      for (std::size_t ja = 0; ja < jb && refined < kMaxRefined; ++ja) {
        const double dt = col.t[jb] - col.t[ja];
        if (dt < min_gap_s) break;  // by time: the rest are closer still
        const Eigen::Vector3d a = col.at(ja), b = col.at(jb);
        if ((b - a).norm() > c.max_speed_mps * dt + loose) continue;
        Line l;
        l.v = (b - a) / dt;
        l.p0 = a - l.v * col.t[ja];
        if (col.count_near(l, loose) < c.min_points) continue;  // most pairs end here
        // Both ends on the best track so far: the same track again.
        if (on_best[col.index[ja]] && on_best[col.index[jb]]) continue;
        ++refined;
        col.near(l, loose, members);
        for (int k = 0; k < kRefinements; ++k) {
          l = fit(pts, members);
          col.near(l, c.tolerance_m, members);
          if (static_cast<int>(members.size()) < c.min_points) break;
        }
        if (static_cast<int>(members.size()) < c.min_points) continue;
        l = fit(pts, members);
        if (l.v.norm() > c.max_speed_mps) continue;
        if (pts[members.back()].t_s - pts[members.front()].t_s < c.min_span_s) continue;
        double ss = 0.0;
        for (std::uint32_t i : members) ss += (pts[i].p - l.at(pts[i].t_s)).squaredNorm();
        const double rms = std::sqrt(ss / static_cast<double>(members.size()));
        if (members.size() > best.size() || (members.size() == best.size() && rms < best_rms)) {
          for (std::uint32_t i : best) on_best[i] = 0;
          for (std::uint32_t i : members) on_best[i] = 1;
          best = members;
          best_rms = rms;
          best_line = l;
        }
      }
    }
    if (best.empty()) break;
    for (std::uint32_t i : best)
      used[i] = 1, on_best[i] = 0;  // a chance alignment is not tried again either
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (std::uint32_t i : best) {
      const Eigen::Vector3d q = pts[i].p - best_line.v * pts[i].t_s;  // moved back to t = 0
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    if (!fits_uav(hi - lo, size)) continue;
    SparseTrack t;
    t.position = best_line.p0;
    t.velocity = best_line.v;
    t.extent = hi - lo;
    t.members = best;
    t.span_s = pts[best.back()].t_s - pts[best.front()].t_s;
    t.rms_m = best_rms;
    tracks.push_back(std::move(t));
  }
  return tracks;
}

}  // namespace uavtrack::detect
