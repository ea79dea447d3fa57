#pragma once
// The detector that needs no model (the default). Each image's points are grouped into
// connected voxels; a UAV is a small group in free space: not joined to the floor, walls or a
// person (whose feet join the floor), no taller than a UAV (a far person's body parts are
// sampled too sparsely to join into one cluster, but their voxels still join into one tall
// group), its motion-compensated size that of the UAV, its lowest point clear of the ground below
// it. Once the static scene (the tracker's, learnt online, or the detector's own) has learnt for a
// few seconds, groups made of background are dropped too (static clutter). When an image holds no
// candidate, the small groups' points are clustered again more loosely, joining the fragments of a
// fast UAV's sparse streak. When there is still none, the sparse points of the last second (a far
// UAV's few returns) are searched for a straight track of constant velocity (sparse_track.hpp). A
// candidate must be seen at consistent places in confirm_images consecutive images.

#include <deque>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "uavtrack/core/static_scene.hpp"
#include "uavtrack/detect/box_to_3d.hpp"
#include "uavtrack/detect/detector.hpp"
#include "uavtrack/detect/sparse_track.hpp"

namespace uavtrack::detect {

struct BuiltinDetectorConfig {
  // The static scene: the tracker's, shared (use_static_scene), or else one of the detector's own
  // with these parameters, learnt from the images. Its answers are used once it has learnt for
  // background_after_s.
  core::StaticSceneConfig scene;
  double background_after_s = 3.0;
  ClusterConfig cluster{0.2, 8};  // a small UAV returns few points: 8 over 30 scans
  UavSizeConfig uav;
  double group_voxel_m = 0.2;    // voxels joined by their 26 neighbours into groups
  double max_streak_m = 4.0;     // larger groups are structure (a UAV's streak is shorter)
  double min_clearance_m = 0.3;  // lowest point of the cluster above the ground below it
  double isolation_m = 0.6;      // no other points this close to the cluster (free space)
  // Nothing between the ground (plus this margin) and the cluster's bottom, within the
  // cluster's horizontal extent: a UAV flies over air, a person's upper body stands on legs.
  double floor_margin_m = 0.25;
  double ground_search_m = 1.5;  // ground: the lowest structure within this horizontal distance
  // The cluster's group (its voxels and their 26-connected neighbours) at most this tall: a
  // cluster in a taller group is a fragment of a larger object, e.g. a far person's torso.
  double max_group_height_m = 1.2;
  // When no cluster is a candidate: the points of all small groups clustered with this wider
  // tolerance (0: off), so that a fast UAV's sparse streak, broken into fragments, is one
  // cluster; taken when it moves at least streak_min_speed_mps and its motion-compensated size
  // fits the UAV.
  double streak_tolerance_m = 0.6;
  double streak_min_speed_mps = 3.0;
  // When there is still no candidate: the points of the last sparse.window_s that belonged to
  // groups too small to judge alone (under twice cluster.min_points, not tall, clear of the
  // ground, nowhere the static scene saw points again and again) are searched for a
  // track of constant velocity; its position now goes through the same checks, and no other
  // remembered point may move along within isolation_m of it.
  SparseTrackConfig sparse;
  double max_background_fraction = 0.5;  // learnt model: a group mostly background is static
  // Points in static voxels are left out before grouping (once the background is ready), so that
  // a UAV flying beside a wall or a pole is a group of its own.
  bool subtract_static = true;
  int confirm_images = 2;           // consecutive images with a consistent candidate
  double confirm_distance_m = 0.5;  // between the prediction and the next candidate
};
core::ConfigErrors validate(const BuiltinDetectorConfig& c);

// Why a cluster was not taken (counted, for the detect command and tests).
struct BuiltinCounters {
  std::uint64_t images = 0;
  std::uint64_t groups = 0;  // small groups looked at, all images
  std::uint64_t rejected_size = 0;
  std::uint64_t rejected_tall = 0;
  std::uint64_t rejected_clearance = 0;
  std::uint64_t rejected_background = 0;
  std::uint64_t rejected_neighbours = 0;
  std::uint64_t rejected_below = 0;
  std::uint64_t streaks = 0;        // fast streaks of several groups judged (second pass)
  std::uint64_t sparse_tracks = 0;  // tracks of sparse points judged (third pass)
  std::uint64_t unconfirmed = 0;
};

// Why a cluster of the last image was not a candidate (for drawing and diagnostics).
enum class Rejection : std::uint8_t { size, tall, clearance, below, neighbours, background };
struct RejectedCluster {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mean of its points
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();    // axis-aligned, not motion-compensated
  int points = 0;
  Rejection why = Rejection::size;
};

class BuiltinDetector final : public Detector {
 public:
  explicit BuiltinDetector(const BuiltinDetectorConfig& config = {});
  ~BuiltinDetector() override;
  std::optional<Detection> detect(const RangeImage& image) override;
  std::string_view name() const override { return "builtin"; }
  // Its points and where they fall: it never looks at a pixel's value.
  RangeImageContent reads() const override { return RangeImageContent::points; }

  const BuiltinCounters& counters() const { return counters_; }
  void use_static_scene(const core::StaticScene* scene) override;
  const core::StaticScene& scene() const { return *scene_; }
  // The candidates of the last image that passed every check but confirmation (for drawing).
  const std::vector<Detection>& candidates() const { return candidates_; }
  // The clusters of the last image that were rejected, and why.
  const std::vector<RejectedCluster>& rejected() const { return rejected_; }

 private:
  struct Scratch;  // per-image buffers, kept between images
  void learn(const RangeImage& image);
  void group_voxels(const RangeImage& image);
  void check(const RangeImage& image, std::span<const std::uint32_t> members, std::uint32_t group);
  void check_streaks(const RangeImage& image);
  void remember_sparse(const RangeImage& image);
  void check_sparse_tracks(const RangeImage& image);
  bool group_is_tall(std::uint32_t group) const;
  Box box_of(const RangeImage& image, std::span<const std::uint32_t> members) const;
  // The checks after the size: clearance, nothing below, free space, not background (the
  // groups marked in the scratch's own_group are the object's own points).
  std::optional<Rejection> judge(const RangeImage& image, const Cluster& cluster,
                                 const Detection& d, std::span<const std::uint32_t> members);
  // ground: the ground below the cluster, when known.
  bool crowded(const Cluster& cluster, const double* ground) const;
  bool something_below(const Cluster& cluster, double ground) const;
  bool ground_at(const Eigen::Vector3d& p, double& ground) const;
  std::optional<Detection> confirm(core::TimeNs t_ns);

  bool background_ready() const { return scene_->learnt_s() + 1e-9 >= c_.background_after_s; }

  BuiltinDetectorConfig c_;
  core::StaticScene own_scene_;
  const core::StaticScene* scene_ = &own_scene_;  // own_scene_, or the tracker's
  core::TimeNs learnt_until_ns_ = 0;              // points up to here were learnt (images overlap)
  bool learnt_any_ = false;
  std::unique_ptr<Scratch> s_;
  struct RememberedPoint {
    Eigen::Vector3f p;
    core::TimeNs t_ns;
  };
  std::deque<RememberedPoint> sparse_points_;  // the last sparse.window_s, oldest first
  core::TimeNs sparse_until_ns_ = 0;           // points up to here were looked at
  std::optional<Detection> pending_;  // the last image's candidate, waiting for confirmation
  core::TimeNs pending_t_ns_ = 0;
  int pending_count_ = 0;
  std::vector<Detection> candidates_;
  std::vector<RejectedCluster> rejected_;
  BuiltinCounters counters_;
};

}  // namespace uavtrack::detect
