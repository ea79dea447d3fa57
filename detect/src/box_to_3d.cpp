#include "uavtrack/detect/box_to_3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "linear_motion_fit.hpp"
#include "voxel_index.hpp"
#include "voxel_key.hpp"

namespace uavtrack::detect {

core::ConfigErrors validate(const ClusterConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "tolerance_m", c.tolerance_m, 0.01, 5.0);
  core::check_range(e, "min_points", c.min_points, 1, 1000000);
  return e;
}

core::ConfigErrors validate(const UavSizeConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "min_size_m", c.min_size_m, 0.0, 10.0);
  core::check_range(e, "max_size_m", c.max_size_m, std::max(0.01, c.min_size_m), 10.0);
  core::check_range(e, "max_height_m", c.max_height_m, 0.01, 10.0);
  return e;
}

std::vector<Cluster> euclidean_clusters(std::span<const Eigen::Vector3f> points,
                                        const ClusterConfig& config) {
  const auto inv = static_cast<float>(1.0 / config.tolerance_m);
  const auto tol2 = static_cast<float>(config.tolerance_m * config.tolerance_m);
  // Cells of the tolerance's size: neighbours of a point lie in its 27 surrounding cells. The
  // points of cell c are order[start[c], start[c + 1]).
  const std::size_t n = points.size();
  std::vector<std::array<int, 3>> cell(n);
  std::vector<std::uint32_t> cell_of_point(n), start, order(n);
  VoxelIndex cells;
  cells.reset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = points[i];
    cell[i] = {static_cast<int>(std::floor(p.x() * inv)), static_cast<int>(std::floor(p.y() * inv)),
               static_cast<int>(std::floor(p.z() * inv))};
    const auto [c, added] = cells.insert(voxel_key::pack(cell[i][0], cell[i][1], cell[i][2]),
                                         static_cast<std::uint32_t>(start.size()));
    if (added) start.push_back(0);
    ++start[c];
    cell_of_point[i] = c;
  }
  std::uint32_t sum = 0;
  for (std::uint32_t& s : start) sum += std::exchange(s, sum);
  start.push_back(sum);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      order[fill[cell_of_point[i]]++] = static_cast<std::uint32_t>(i);
  }
  // Each cell's occupied neighbour cells (itself included), looked up once per cell.
  const std::size_t cell_count = start.size() - 1;
  std::vector<std::uint32_t> near_start(cell_count + 1, 0), near;
  std::vector<std::array<int, 3>> cell_at(cell_count);
  for (std::size_t i = 0; i < n; ++i) cell_at[cell_of_point[i]] = cell[i];
  for (std::size_t k = 0; k < cell_count; ++k) {
    const auto& c = cell_at[k];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint32_t m = cells.find(voxel_key::pack(c[0] + dx, c[1] + dy, c[2] + dz));
          if (m != VoxelIndex::kNone) near.push_back(m);
        }
    near_start[k + 1] = static_cast<std::uint32_t>(near.size());
  }
  // order[start[c], free_end[c]): the points of cell c in no cluster yet. A point that joins one
  // leaves that range (swapped with its last), so it is not looked at again: a dense cell costs
  // each neighbour its points still free, not all of them. The clusters are the same.
  std::vector<std::uint32_t> free_end(start.begin() + 1, start.end()), slot(n);
  for (std::uint32_t o = 0; o < n; ++o) slot[order[o]] = o;
  const auto take = [&](std::uint32_t j) {
    const std::uint32_t last = --free_end[cell_of_point[j]];
    const std::uint32_t moved = order[last];
    order[slot[j]] = moved;
    slot[moved] = slot[j];
    order[last] = j;
    slot[j] = last;
  };
  std::vector<std::uint8_t> seen(points.size(), 0);
  std::vector<Cluster> clusters;
  std::vector<std::uint32_t> queue;
  for (std::size_t seed = 0; seed < points.size(); ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    take(static_cast<std::uint32_t>(seed));
    queue.assign(1, static_cast<std::uint32_t>(seed));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t i = queue[q];
      const std::uint32_t ci = cell_of_point[i];
      for (std::uint32_t e = near_start[ci]; e < near_start[ci + 1]; ++e) {
        const std::uint32_t k = near[e];
        for (std::uint32_t o = start[k]; o < free_end[k];) {
          const std::uint32_t j = order[o];
          if ((points[j] - points[i]).squaredNorm() > tol2) {
            ++o;
            continue;
          }
          seen[j] = 1;
          take(j);  // order[o] is now a point not looked at yet
          queue.push_back(j);
        }
      }
    }
    if (static_cast<int>(queue.size()) < config.min_points) continue;
    Cluster cl;
    cl.members = queue;
    std::sort(cl.members.begin(), cl.members.end());
    cl.min = Eigen::Vector3d::Constant(1e300);
    cl.max = Eigen::Vector3d::Constant(-1e300);
    for (std::uint32_t i : cl.members) {
      const Eigen::Vector3d p = points[i].cast<double>();
      cl.centre += p;
      cl.min = cl.min.cwiseMin(p);
      cl.max = cl.max.cwiseMax(p);
    }
    cl.centre /= static_cast<double>(cl.members.size());
    clusters.push_back(std::move(cl));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const Cluster& a, const Cluster& b) { return a.range_m() < b.range_m(); });
  return clusters;
}

bool fits_uav(const Eigen::Vector3d& extent, const UavSizeConfig& size) {
  const double largest = extent.maxCoeff();
  return largest >= size.min_size_m && largest <= size.max_size_m &&
         extent.z() <= size.max_height_m;
}

std::optional<Detection> detection_from_cluster(const RangeImage& image,
                                                std::span<const std::uint32_t> members,
                                                const Box& box, const UavSizeConfig& size) {
  if (members.empty()) return std::nullopt;
  const auto pts = image.points();
  const LinearMotionFit fit = fit_linear_motion(members.size(), [&](std::size_t k, double& t) {
    const core::Point& p = pts[members[k]];
    t = core::to_seconds(p.t_ns - image.t_ns);
    return Eigen::Vector3d(p.x, p.y, p.z);
  });
  constexpr double kMinTimeSpread = 0.02;  // s (1 sigma): shorter spans give no usable velocity
  constexpr double kMaxSpeed = 30.0;       // m/s: a faster fit is noise, not a UAV
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (members.size() >= 10 && fit.time_variance >= kMinTimeSpread * kMinTimeSpread) v = fit.v;
  if (v.norm() > kMaxSpeed) v = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (std::uint32_t i : members) {
    const double dt = core::to_seconds(pts[i].t_ns - image.t_ns);
    const Eigen::Vector3d q = Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z) - v * dt;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Vector3d extent = hi - lo;
  if (!fits_uav(extent, size)) return std::nullopt;
  Detection d;
  d.box = box;
  d.score = box.score;
  d.position = fit.p_mean - v * fit.t_mean;  // the fit at the image's time (dt = 0)
  d.velocity = v;
  d.extent = extent;
  d.cluster_points = static_cast<int>(members.size());
  d.range_m = d.position.norm();
  return d;
}

std::optional<Detection> box_to_detection(const RangeImage& image, const Box& box,
                                          const ClusterConfig& cluster, const UavSizeConfig& size) {
  const std::vector<std::uint32_t> inside = image.points_in_box(box.rect);
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(inside.size());
  for (std::uint32_t i : inside) {
    const core::Point& p = image.points()[i];
    pts.emplace_back(p.x, p.y, p.z);
  }
  std::vector<std::uint32_t> members;
  for (const Cluster& c : euclidean_clusters(pts, cluster)) {  // nearest first
    members.clear();
    for (std::uint32_t m : c.members) members.push_back(inside[m]);
    if (auto d = detection_from_cluster(image, members, box, size)) return d;
  }
  return std::nullopt;
}

}  // namespace uavtrack::detect
