#include "uavtrack/detect/builtin_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "voxel_index.hpp"
#include "voxel_key.hpp"
#include "voxel_neighbours.hpp"

namespace uavtrack::detect {

namespace {
using voxel_key::pack;
using Cell = std::array<std::int64_t, 3>;

constexpr std::uint32_t kStaticPoint = 0xFFFFFFFFU;  // voxel_of_point of a static point

std::int64_t cell_of(double v, double inv) {
  return static_cast<std::int64_t>(std::floor(v * inv));
}

// The bounding box of the pixels of n points (position(k): the k-th); empty when none projects.
template <typename Position>
PixelRect pixel_box(const RangeImage& image, std::size_t n, Position position) {
  int u0 = image.width(), v0 = image.height(), u1 = -1, v1 = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = position(k);
    int u = 0, v = 0;
    if (!image.project(p.x(), p.y(), p.z(), u, v)) continue;
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  return u1 >= u0 ? PixelRect{u0, v0, u1 - u0 + 1, v1 - v0 + 1} : PixelRect{};
}

// A track of sparse points as a detection at the image's time; its box: the pixels of its points.
Detection sparse_detection(const RangeImage& image, const SparseTrack& tr,
                           std::span<const TimedPoint> pts, int min_points) {
  Detection d;
  d.position = tr.position;
  d.velocity = tr.velocity;
  d.extent = tr.extent;
  d.cluster_points = static_cast<int>(tr.members.size());
  d.range_m = tr.position.norm();
  d.box.rect = pixel_box(image, tr.members.size(), [&](std::size_t k) {
    return Eigen::Vector3f(pts[tr.members[k]].p.cast<float>());
  });
  d.box.score = d.score = static_cast<float>(
      std::min(1.0, static_cast<double>(tr.members.size()) / (2.0 * min_points)));
  return d;
}

// Another point, moved back along the track to the image's time, lies within isolation_m of the
// track's box.
bool moves_with_company(std::span<const TimedPoint> pts, const SparseTrack& tr, const Cluster& box,
                        double isolation_m) {
  std::vector<std::uint8_t> member(pts.size(), 0);
  for (std::uint32_t i : tr.members) member[i] = 1;
  const double r2 = isolation_m * isolation_m;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (member[i]) continue;
    const Eigen::Vector3d q = pts[i].p - tr.velocity * pts[i].t_s;
    if ((q.cwiseMax(box.min).cwiseMin(box.max) - q).squaredNorm() <= r2) return true;
  }
  return false;
}
}  // namespace

// Per-image buffers, kept between images: the voxel tables of a run are reused, not reallocated.
struct BuiltinDetector::Scratch {
  VoxelIndex voxel_of_key;                    // voxel key -> voxel index
  std::vector<Cell> cells;                    // per voxel: its cell
  std::vector<float> lowest_z;                // per voxel: its lowest point
  std::vector<std::uint8_t> small_group;      // per group (at its index): a candidate group
  std::vector<std::uint8_t> own_group;        // per group: part of the object being judged
  std::vector<std::uint32_t> voxel_of_point;  // per point of the image
  std::vector<std::uint32_t> group_of_voxel;  // per voxel: its group (the smallest voxel index)
  std::vector<KeyedVoxel> by_key;             // the voxels, sorted by key to find neighbours
  std::vector<Cell> lo, hi;                   // per group (at its index): extent in cells
  VoxelIndex ground_of_cell;                  // horizontal cell -> index into ground_z
  std::vector<float> ground_z;                // lowest structure point per horizontal cell
  float lowest_structure_z = 0.0F;
  bool have_structure = false;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> small;  // (group, point) of small groups
  std::vector<std::uint32_t> group_points, members;
  std::vector<Eigen::Vector3f> pts;
  std::vector<core::Point> fresh;
  std::vector<TimedPoint> timed;
  std::vector<std::uint32_t> marked;  // groups marked in own_group, to unmark

  std::uint32_t find(std::uint32_t a) {  // union-find root, with path halving
    while (group_of_voxel[a] != a) a = group_of_voxel[a] = group_of_voxel[group_of_voxel[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) group_of_voxel[std::max(a, b)] = std::min(a, b);
  }
};

core::ConfigErrors validate(const BuiltinDetectorConfig& c) {
  core::ConfigErrors e;
  const auto prefixed = [&e](const core::ConfigErrors& sub, const char* prefix) {
    for (core::ConfigError x : sub) {
      x.parameter = std::string(prefix) + x.parameter;
      e.push_back(std::move(x));
    }
  };
  prefixed(core::validate(c.scene, "scene"), "");
  core::check_range(e, "background_after_s", c.background_after_s, 0.0, 1e4);
  prefixed(validate(c.cluster), "cluster.");
  prefixed(validate(c.uav), "uav.");
  core::check_range(e, "group_voxel_m", c.group_voxel_m, 0.05, 2.0);
  core::check_range(e, "max_streak_m", c.max_streak_m, std::max(0.1, c.uav.max_size_m), 100.0);
  core::check_range(e, "min_clearance_m", c.min_clearance_m, 0.0, 100.0);
  core::check_range(e, "isolation_m", c.isolation_m, 0.0, 10.0);
  core::check_range(e, "floor_margin_m", c.floor_margin_m, 0.0, 10.0);
  core::check_range(e, "ground_search_m", c.ground_search_m, 0.0, 100.0);
  core::check_range(e, "max_group_height_m", c.max_group_height_m, c.uav.max_height_m, 10.0);
  if (c.streak_tolerance_m != 0.0)
    core::check_range(e, "streak_tolerance_m", c.streak_tolerance_m, c.cluster.tolerance_m, 5.0);
  core::check_range(e, "streak_min_speed_mps", c.streak_min_speed_mps, 0.1, 100.0);
  prefixed(validate(c.sparse), "sparse.");
  core::check_range(e, "max_background_fraction", c.max_background_fraction, 0.0, 1.0);
  core::check_range(e, "confirm_images", c.confirm_images, 1, 100);
  core::check_range(e, "confirm_distance_m", c.confirm_distance_m, 0.01, 10.0);
  return e;
}

BuiltinDetector::BuiltinDetector(const BuiltinDetectorConfig& config)
    : c_(config), own_scene_(config.scene), s_(std::make_unique<Scratch>()) {}

void BuiltinDetector::use_static_scene(const core::StaticScene* scene) {
  scene_ = scene != nullptr ? scene : &own_scene_;
}

BuiltinDetector::~BuiltinDetector() = default;

bool BuiltinDetector::crowded(const Cluster& cl, const double* ground) const {
  const double inv = 1.0 / c_.group_voxel_m;
  Cell lo{}, hi{};
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = cell_of(cl.min[static_cast<int>(k)] - c_.isolation_m, inv);
    hi[k] = cell_of(cl.max[static_cast<int>(k)] + c_.isolation_m, inv);
  }
  // The floor below is no neighbour (min_clearance_m judges it): a UAV may fly low.
  if (ground) lo[2] = std::max(lo[2], cell_of(*ground + c_.floor_margin_m, inv));
  for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
        const std::uint32_t v = s_->voxel_of_key.find(pack(x, y, z));
        if (v != VoxelIndex::kNone && !s_->own_group[s_->group_of_voxel[v]]) return true;
      }
  return false;
}

bool BuiltinDetector::something_below(const Cluster& cl, double ground) const {
  const double inv = 1.0 / c_.group_voxel_m;
  const double margin = 0.5 * c_.group_voxel_m;
  const std::int64_t z0 = cell_of(ground + c_.floor_margin_m, inv),
                     z1 = cell_of(cl.min.z(), inv) - 1;
  for (std::int64_t x = cell_of(cl.min.x() - margin, inv); x <= cell_of(cl.max.x() + margin, inv);
       ++x)
    for (std::int64_t y = cell_of(cl.min.y() - margin, inv); y <= cell_of(cl.max.y() + margin, inv);
         ++y)
      for (std::int64_t z = z0; z <= z1; ++z) {
        const std::uint32_t v = s_->voxel_of_key.find(pack(x, y, z));
        if (v != VoxelIndex::kNone && !s_->own_group[s_->group_of_voxel[v]]) return true;
      }
  return false;
}

bool BuiltinDetector::ground_at(const Eigen::Vector3d& p, double& ground) const {
  bool known = false;
  const double inv = 1.0 / c_.ground_search_m;
  const std::int64_t gx = cell_of(p.x(), inv), gy = cell_of(p.y(), inv);
  for (std::int64_t i = -1; i <= 1; ++i)
    for (std::int64_t j = -1; j <= 1; ++j) {
      const std::uint32_t g = s_->ground_of_cell.find(pack(gx + i, gy + j, 0));
      if (g == VoxelIndex::kNone) continue;
      const double z = s_->ground_z[g];
      if (!known || z < ground) ground = z;
      known = true;
    }
  if (!known && s_->have_structure) ground = s_->lowest_structure_z, known = true;
  if (!known) known = scene_->ground_below(p.x(), p.y(), ground);
  return known;
}

Box BuiltinDetector::box_of(const RangeImage& image, std::span<const std::uint32_t> members) const {
  const auto all = image.points();
  Box box;  // the pixels of the members
  box.rect = pixel_box(image, members.size(), [&](std::size_t k) {
    const core::Point& p = all[members[k]];
    return Eigen::Vector3f(p.x, p.y, p.z);
  });
  box.score = static_cast<float>(
      std::min(1.0, static_cast<double>(members.size()) / (2.0 * c_.cluster.min_points)));
  return box;
}

std::optional<Rejection> BuiltinDetector::judge(const RangeImage& image, const Cluster& cl,
                                                const Detection& d,
                                                std::span<const std::uint32_t> members) {
  const auto all = image.points();
  // Clear of the ground: a box pushed along the floor has the size of a UAV, not the height.
  const double bottom = d.position.z() - 0.5 * d.extent.z();
  double ground = 0.0;
  const bool known = ground_at(d.position, ground);
  if (known && bottom - ground < c_.min_clearance_m) {
    ++counters_.rejected_clearance;
    return Rejection::clearance;
  }
  if (known && something_below(cl, ground)) {
    ++counters_.rejected_below;
    return Rejection::below;
  }
  // Free space around it: a fragment of a wall or of a sparsely sampled object has neighbours.
  if (c_.isolation_m > 0.0 && crowded(cl, known ? &ground : nullptr)) {
    ++counters_.rejected_neighbours;
    return Rejection::neighbours;
  }
  // Static clutter, once the static scene has been learnt.
  if (background_ready()) {
    std::size_t static_points = 0;
    for (std::uint32_t i : members)
      if (scene_->near_static(Eigen::Vector3f(all[i].x, all[i].y, all[i].z))) ++static_points;
    if (static_cast<double>(static_points) >
        c_.max_background_fraction * static_cast<double>(members.size())) {
      ++counters_.rejected_background;
      return Rejection::background;
    }
  }
  return std::nullopt;
}

bool BuiltinDetector::group_is_tall(std::uint32_t g) const {
  return static_cast<double>(s_->hi[g][2] - s_->lo[g][2] + 1) * c_.group_voxel_m >
         c_.max_group_height_m + 1e-9;
}

void BuiltinDetector::check(const RangeImage& image, std::span<const std::uint32_t> group,
                            std::uint32_t group_id) {
  const auto all = image.points();
  std::vector<Eigen::Vector3f>& pts = s_->pts;
  pts.clear();
  for (std::uint32_t i : group) pts.emplace_back(all[i].x, all[i].y, all[i].z);
  // A group taller than a UAV: its clusters are parts of a larger object (a far person's torso
  // and head are sampled too sparsely to cluster together, yet their voxels join).
  const bool tall = group_is_tall(group_id);
  s_->own_group[group_id] = 1;  // the group's other points are no neighbours of its clusters
  for (const Cluster& cl : euclidean_clusters(pts, c_.cluster)) {
    const auto reject = [&](Rejection why) {
      rejected_.push_back(
          RejectedCluster{cl.centre, cl.extent(), static_cast<int>(cl.members.size()), why});
    };
    std::vector<std::uint32_t>& members = s_->members;
    members.clear();
    for (std::uint32_t m : cl.members) members.push_back(group[m]);
    const auto d = detection_from_cluster(image, members, box_of(image, members), c_.uav);
    if (!d) {
      ++counters_.rejected_size;
      reject(Rejection::size);
      continue;
    }
    if (tall) {
      ++counters_.rejected_tall;
      reject(Rejection::tall);
      continue;
    }
    if (const auto why = judge(image, cl, *d, members)) {
      reject(*why);
      continue;
    }
    candidates_.push_back(*d);
  }
  s_->own_group[group_id] = 0;
}

void BuiltinDetector::check_streaks(const RangeImage& image) {
  // A fast UAV's few returns spread along its path over the integrated scans and fall into
  // fragments smaller than a cluster: the points of all small groups clustered again with a
  // wider tolerance; a fast streak whose motion-compensated size fits the UAV is a candidate.
  const auto all = image.points();
  Scratch& s = *s_;
  std::vector<Eigen::Vector3f>& pts = s.pts;
  pts.clear();
  for (std::uint32_t i : s.group_points) pts.emplace_back(all[i].x, all[i].y, all[i].z);
  // A looser link admits more chance alignments, so a streak needs a few more points than a
  // cluster: at least 10 (the first pass's min_points is 8 by default).
  const ClusterConfig wide{c_.streak_tolerance_m, std::max(c_.cluster.min_points, 10)};
  std::vector<std::uint32_t> groups;
  for (const Cluster& cl : euclidean_clusters(pts, wide)) {
    std::vector<std::uint32_t>& members = s.members;
    members.clear();
    groups.clear();
    for (std::uint32_t m : cl.members) {
      const std::uint32_t i = s.group_points[m];
      members.push_back(i);
      const std::uint32_t g = s.group_of_voxel[s.voxel_of_point[i]];
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    }
    if (groups.size() < 2) continue;  // one group: the first pass judged it
    const auto d = detection_from_cluster(image, members, box_of(image, members), c_.uav);
    if (!d || d->velocity.norm() < c_.streak_min_speed_mps) continue;  // a still streak is clutter
    ++counters_.streaks;
    for (std::uint32_t g : groups) s.own_group[g] = 1;
    const auto why = judge(image, cl, *d, members);
    for (std::uint32_t g : groups) s.own_group[g] = 0;
    if (why) {
      rejected_.push_back(
          RejectedCluster{cl.centre, cl.extent(), static_cast<int>(cl.members.size()), *why});
      continue;
    }
    candidates_.push_back(*d);
  }
}

void BuiltinDetector::remember_sparse(const RangeImage& image) {
  // The newest scans' points of the groups too small to be judged alone (and of those up to
  // twice that: a far UAV's group may reach min_points by chance and still fail), not tall, clear
  // of the ground, and nowhere the static scene saw points again and again. Once the background
  // is learnt: before, a static point may not yet be known.
  const auto all = image.points();
  Scratch& s = *s_;
  core::TimeNs newest = sparse_until_ns_;
  for (std::size_t a = 0; a < s.small.size();) {
    std::size_t b = a;
    while (b < s.small.size() && s.small[b].first == s.small[a].first) ++b;
    if (static_cast<int>(b - a) < 2 * c_.cluster.min_points && !group_is_tall(s.small[a].first))
      for (std::size_t k = a; k < b; ++k) {
        const core::Point& p = all[s.small[k].second];
        if (p.t_ns <= sparse_until_ns_) continue;
        newest = std::max(newest, p.t_ns);
        const Eigen::Vector3f q(p.x, p.y, p.z);
        // A UAV's every point clears the ground (its lowest must): far floor is sampled too
        // sparsely to be learnt as background.
        double ground = 0.0;
        if (ground_at(q.cast<double>(), ground) && p.z - ground < c_.min_clearance_m) continue;
        if (!scene_->seen_repeatedly(q)) sparse_points_.push_back({q, p.t_ns});
      }
    a = b;
  }
  for (const core::Point& p : all) newest = std::max(newest, p.t_ns);
  sparse_until_ns_ = newest;
  // Kept in time order: each image adds only points newer than the last image's.
  const core::TimeNs oldest =
      image.t_ns -
      static_cast<core::TimeNs>(c_.sparse.window_s * static_cast<double>(core::kNsPerSecond));
  while (!sparse_points_.empty() && sparse_points_.front().t_ns < oldest)
    sparse_points_.pop_front();
}

void BuiltinDetector::check_sparse_tracks(const RangeImage& image) {
  Scratch& s = *s_;
  s.timed.clear();
  for (const RememberedPoint& r : sparse_points_)
    s.timed.push_back({r.p.cast<double>(), core::to_seconds(r.t_ns - image.t_ns)});
  const double inv = 1.0 / c_.group_voxel_m;
  for (const SparseTrack& tr : find_sparse_tracks(s.timed, c_.sparse, c_.uav)) {
    ++counters_.sparse_tracks;
    const Detection d = sparse_detection(image, tr, s.timed, c_.sparse.min_points);
    Cluster cl;
    cl.centre = d.position;
    cl.min = d.position - 0.5 * d.extent;
    cl.max = d.position + 0.5 * d.extent;
    const auto reject = [&](Rejection why) {
      rejected_.push_back(RejectedCluster{cl.centre, cl.extent(), d.cluster_points, why});
    };
    // Nothing else remembered moves along with it: a far person's head and legs do.
    if (moves_with_company(s.timed, tr, cl, c_.isolation_m)) {
      ++counters_.rejected_neighbours;
      reject(Rejection::neighbours);
      continue;
    }
    // The track's points in this image are its own, not neighbours.
    s.marked.clear();
    for (std::uint32_t i : tr.members) {
      const Eigen::Vector3d& p = s.timed[i].p;
      const std::uint32_t v =
          s.voxel_of_key.find(pack(cell_of(p.x(), inv), cell_of(p.y(), inv), cell_of(p.z(), inv)));
      if (v == VoxelIndex::kNone) continue;
      const std::uint32_t g = s.group_of_voxel[v];
      if (!s.own_group[g]) s.own_group[g] = 1, s.marked.push_back(g);
    }
    const auto why = judge(image, cl, d, {});  // its points are not background: none was kept
    for (std::uint32_t g : s.marked) s.own_group[g] = 0;
    if (why) {
      reject(*why);
      continue;
    }
    candidates_.push_back(d);
  }
}

void BuiltinDetector::learn(const RangeImage& image) {
  // Learn each point once: consecutive images share most of their integrated scans.
  std::vector<core::Point>& fresh = s_->fresh;
  fresh.clear();
  core::TimeNs newest = learnt_until_ns_;
  for (const core::Point& p : image.points())
    if (!learnt_any_ || p.t_ns > learnt_until_ns_) {
      fresh.push_back(p);
      newest = std::max(newest, p.t_ns);
    }
  own_scene_.learn(fresh);
  learnt_until_ns_ = newest;
  learnt_any_ = true;
}

void BuiltinDetector::group_voxels(const RangeImage& image) {
  const auto all = image.points();
  Scratch& s = *s_;
  // Voxels of the image's points, and their groups (26-neighbour connected components).
  const double inv = 1.0 / c_.group_voxel_m;
  s.voxel_of_key.reset(all.size() / 2 + 16);
  s.voxel_of_point.resize(all.size());
  s.cells.clear();
  s.by_key.clear();
  s.lowest_z.clear();
  // Points of the learnt static scene take part in nothing: a UAV beside a wall is not joined to
  // it, and the wall is no neighbour of it.
  const bool subtract = c_.subtract_static && background_ready();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (subtract && scene_->is_static(Eigen::Vector3f(all[i].x, all[i].y, all[i].z))) {
      s.voxel_of_point[i] = kStaticPoint;
      continue;
    }
    const Cell c{cell_of(all[i].x, inv), cell_of(all[i].y, inv), cell_of(all[i].z, inv)};
    const std::uint64_t key = pack(c[0], c[1], c[2]);
    const auto [v, added] = s.voxel_of_key.insert(key, static_cast<std::uint32_t>(s.cells.size()));
    if (added) {
      s.by_key.push_back({key, v});
      s.cells.push_back(c);
      s.lowest_z.push_back(all[i].z);
    } else {
      s.lowest_z[v] = std::min(s.lowest_z[v], all[i].z);
    }
    s.voxel_of_point[i] = v;
  }
  const auto n = static_cast<std::uint32_t>(s.cells.size());
  s.group_of_voxel.resize(n);
  for (std::uint32_t v = 0; v < n; ++v) s.group_of_voxel[v] = v;
  // Whatever the order of the joins, a group's root is its smallest voxel index.
  for_each_neighbour_pair(s.by_key, [&s](std::uint32_t a, std::uint32_t b) { s.join(a, b); });
  for (std::uint32_t v = 0; v < n; ++v) s.group_of_voxel[v] = s.find(v);  // every voxel: its root
  // Each group's extent in voxels (kept at the group's index).
  s.lo.assign(s.cells.begin(), s.cells.end());
  s.hi.assign(s.cells.begin(), s.cells.end());
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t g = s.group_of_voxel[v];
    for (std::size_t k = 0; k < 3; ++k) {
      s.lo[g][k] = std::min(s.lo[g][k], s.cells[v][k]);
      s.hi[g][k] = std::max(s.hi[g][k], s.cells[v][k]);
    }
  }
}

std::optional<Detection> BuiltinDetector::detect(const RangeImage& image) {
  ++counters_.images;
  candidates_.clear();
  rejected_.clear();
  if (scene_ == &own_scene_) learn(image);
  group_voxels(image);
  Scratch& s = *s_;
  const auto all = image.points();

  // Small groups are candidates, the rest structure.
  const auto max_cells = static_cast<std::int64_t>(std::ceil(c_.max_streak_m / c_.group_voxel_m));
  const auto is_small = [&](std::uint32_t g) {
    for (std::size_t k = 0; k < 3; ++k)
      if (s.hi[g][k] - s.lo[g][k] + 1 > max_cells) return false;
    return true;
  };
  const auto n = static_cast<std::uint32_t>(s.cells.size());
  s.small_group.assign(n, 0);
  s.own_group.assign(n, 0);
  for (std::uint32_t v = 0; v < n; ++v)
    if (s.group_of_voxel[v] == v) s.small_group[v] = is_small(v) ? 1 : 0;
  // Ground: the lowest structure point per horizontal cell of ground_search_m (by voxel centre).
  s.ground_of_cell.reset(256);
  s.ground_z.clear();
  s.have_structure = false;
  const double ginv = 1.0 / c_.ground_search_m;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (s.small_group[s.group_of_voxel[v]]) continue;
    const float z = s.lowest_z[v];
    const double x = (static_cast<double>(s.cells[v][0]) + 0.5) * c_.group_voxel_m;
    const double y = (static_cast<double>(s.cells[v][1]) + 0.5) * c_.group_voxel_m;
    const auto [k, added] = s.ground_of_cell.insert(pack(cell_of(x, ginv), cell_of(y, ginv), 0),
                                                    static_cast<std::uint32_t>(s.ground_z.size()));
    if (added)
      s.ground_z.push_back(z);
    else
      s.ground_z[k] = std::min(s.ground_z[k], z);
    s.lowest_structure_z = s.have_structure ? std::min(s.lowest_structure_z, z) : z;
    s.have_structure = true;
  }
  s.small.clear();
  for (std::uint32_t i = 0; i < all.size(); ++i) {
    if (s.voxel_of_point[i] == kStaticPoint) continue;
    const std::uint32_t g = s.group_of_voxel[s.voxel_of_point[i]];
    if (s.small_group[g]) s.small.emplace_back(g, i);
  }
  // Candidates, in a deterministic order: a group's index is that of its first point's voxel.
  std::sort(s.small.begin(), s.small.end());
  s.group_points.clear();
  for (const auto& gp : s.small) s.group_points.push_back(gp.second);
  for (std::size_t a = 0; a < s.small.size();) {
    std::size_t b = a;
    while (b < s.small.size() && s.small[b].first == s.small[a].first) ++b;
    if (static_cast<int>(b - a) >= c_.cluster.min_points) {
      ++counters_.groups;
      check(image, std::span<const std::uint32_t>(s.group_points).subspan(a, b - a),
            s.small[a].first);
    }
    a = b;
  }
  if (candidates_.empty() && c_.streak_tolerance_m > 0.0) check_streaks(image);
  if (c_.sparse.window_s > 0.0 && background_ready()) {
    remember_sparse(image);
    if (candidates_.empty()) check_sparse_tracks(image);
  }
  std::stable_sort(candidates_.begin(), candidates_.end(),
                   [](const Detection& a, const Detection& b) { return a.range_m < b.range_m; });
  return confirm(image.t_ns);
}

std::optional<Detection> BuiltinDetector::confirm(core::TimeNs t_ns) {
  // Confirmation: the same object (where the last candidate's velocity puts it) again.
  std::optional<Detection> confirmed;
  const Detection* next = nullptr;
  if (pending_) {
    const double dt = core::to_seconds(t_ns - pending_t_ns_);
    const Eigen::Vector3d predicted = pending_->position + pending_->velocity * dt;
    for (const Detection& d : candidates_)
      if ((d.position - predicted).norm() <= c_.confirm_distance_m) {
        next = &d;
        break;
      }
  }
  if (next) {
    ++pending_count_;
  } else {
    if (pending_) ++counters_.unconfirmed;
    pending_count_ = candidates_.empty() ? 0 : 1;
    next = candidates_.empty() ? nullptr : &candidates_.front();
  }
  if (next) {
    pending_ = *next;
    pending_t_ns_ = t_ns;
    if (pending_count_ >= c_.confirm_images) {
      confirmed = *next;
      pending_.reset();
      pending_count_ = 0;
    }
  } else {
    pending_.reset();
  }
  return confirmed;
}

}  // namespace uavtrack::detect
