#pragma once
// The static scene as voxels: learnt from the first range images (each image's points counted
// once per voxel); a voxel occupied in at least static_fraction of them is background. Points in
// or next to a background voxel are not foreground. Also the ground height below a place.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/point.hpp"

namespace uavtrack::detect {

struct BackgroundConfig {
  double voxel_m = 0.25;
  int learn_images = 30;         // images learnt (every 10 scans: the first 3 s), then frozen
  int min_learn_images = 5;      // foreground is asked for only after this many (or all)
  double static_fraction = 0.3;  // of the learnt images in which a voxel holds points
  double ground_cell_m = 1.0;    // ground height: lowest background voxel in cells this size
  double ground_search_m = 1.5;  // ... within this horizontal distance
};
core::ConfigErrors validate(const BackgroundConfig& c);

class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundConfig& config = {});

  // Learns one image's points (ignored once learn_images have been learnt).
  void learn(std::span<const core::Point> points);
  int learnt_images() const { return images_; }
  bool ready() const { return images_ >= std::min(c_.min_learn_images, c_.learn_images); }
  bool frozen() const { return images_ >= c_.learn_images; }

  // The point lies in a background voxel or one of its 26 neighbours.
  bool is_background(const Eigen::Vector3f& p) const;
  // The point lies in or next to a voxel that held points in at least min_images learnt images:
  // stricter than is_background, for a surface sampled too sparsely to be static (a box's top
  // seen edge-on).
  bool seen_while_learning(const Eigen::Vector3f& p, int min_images) const;
  // Lowest background height within ground_search_m of (x, y); false when none is known.
  bool ground_below(double x, double y, double& z) const;

 private:
  std::uint64_t key(const Eigen::Vector3f& p) const;
  bool is_static(std::uint64_t key) const;
  template <typename Pred>
  bool in_or_next_to(const Eigen::Vector3f& p, Pred voxel_holds) const;
  void rebuild_ground() const;

  BackgroundConfig c_;
  int images_ = 0;
  struct Voxel {
    int images = 0;
    int last_image = -1;
    float min_z = 0.0F;
  };
  std::unordered_map<std::uint64_t, Voxel> voxels_;
  // xy cell -> lowest static z; rebuilt on the first ground query after learning changed it.
  mutable std::unordered_map<std::uint64_t, float> ground_;
  mutable bool ground_valid_ = false;
};

}  // namespace uavtrack::detect
