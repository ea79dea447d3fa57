#pragma once
// The static scene, learnt online: voxels and how often they hold points over time, and the
// ground below. One model serves the tracker (points of static structure are not gathered) and
// the detector (a group mostly of background is not a UAV).
//
// Time is cut into bins (bin_s); a voxel counts once per bin in which it holds a point. Its
// occupancy is a count that forgets with the time constant memory_s, compared with what a voxel
// occupied in every bin since the model started would count: a voxel occupied in at least
// static_fraction of them is static. A wall or the floor is static within a few bins; a person
// walking by, or a UAV flying, never is; a box set down becomes static after about
// static_fraction * memory_s. Points near the tracked UAV are not learnt (learn's `except`), so a
// hovering UAV never turns into background while it is tracked.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

struct StaticSceneConfig {
  double voxel_m = 0.25;
  double bin_s = 0.1;            // occupancy counts once per voxel per bin
  double memory_s = 10.0;        // time constant of forgetting
  double static_fraction = 0.3;  // of the bins (forgetting included) in which a voxel holds points
  double ready_s = 0.5;          // the model answers only after learning this long
  double ground_cell_m = 1.0;    // ground height: the lowest surface seen, in cells this size
  double ground_search_m = 1.5;  // ... within this horizontal distance
  // Clear the table that making room will need ahead of it, a slice per learn() call, so that no
  // call pays for touching its memory at once (live: every state on time). Memory is touched that
  // may not be needed; the answers do not depend on it. Not a configuration key.
  bool clear_ahead = false;
};
ConfigErrors validate(const StaticSceneConfig& c, const std::string& prefix = "scene");

// A sphere whose points are not learnt (the tracked UAV).
struct ExclusionZone {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

class StaticScene {
 public:
  explicit StaticScene(const StaticSceneConfig& config = {});

  // Learns points (any order; each counted in the bin of its own time). NaN, inf and (0,0,0)
  // points are skipped, and so are the points inside `except`. Time running backwards by more than
  // a bin (a restarted sensor clock) continues the bins from where they were.
  void learn(std::span<const Point> points, const ExclusionZone* except = nullptr);
  void clear();

  // Seconds of sensor time learnt; the model answers only once ready().
  double learnt_s() const;
  bool ready() const { return learnt_s() + 1e-9 >= c_.ready_s; }

  // The voxel holding p is static.
  bool is_static(const Eigen::Vector3f& p) const;
  // p lies in a static voxel or one of its 26 neighbours.
  bool near_static(const Eigen::Vector3f& p) const;
  // p lies in or next to a voxel that held points again and again (in two bins or more, at least
  // a second apart, forgetting aside): a surface sampled too sparsely to be static (a box's top
  // seen edge-on), which a far UAV flying by never is.
  bool seen_repeatedly(const Eigen::Vector3f& p) const;
  // Bins in which the voxel holding p held points (saturating at 127; 0 when unknown).
  int bins_seen_at(const Eigen::Vector3f& p) const;
  // Forgets the voxels within radius_m of centre: a track starts there, so whatever the scene
  // learnt of that place (a UAV hovering before the start) is not background.
  void forget(const Eigen::Vector3d& centre, double radius_m);
  // The ground: the lowest surface seen in several bins within ground_search_m of (x, y); false
  // when none is known.
  bool ground_below(double x, double y, double& z) const;

  std::size_t voxels() const { return size_; }
  std::uint64_t voxels_refused() const { return dropped_; }
  const StaticSceneConfig& config() const { return c_; }

 private:
  // 16 bytes: a word with the voxel's key (14 bits per axis), its lowest point's height inside it
  // (8 bits), the bins it held points in (7 bits, saturating) and the bins from the first to the
  // newest of them (7 bits, saturating); the occupancy count and the newest bin. All zero: a free
  // slot (no key is 0).
  struct Voxel {
    std::uint64_t word = 0;
    float score = 0.0F;          // bins occupied, forgetting since last_bin not yet applied
    std::uint32_t last_bin = 0;  // newest bin in which it held a point
  };
  // Open addressing, at most half full; its size a power of two.
  using Table = std::vector<Voxel>;
  static constexpr std::uint64_t kKeyMask = (std::uint64_t{1} << 42) - 1;
  static constexpr std::uint64_t kFree = 0;
  // No axis index reaches the all-ones key: a point beyond the keys' reach, and in a table being
  // moved, a slot whose voxel has moved to the new table.
  static constexpr std::uint64_t kNoKey = kKeyMask;
  static std::uint64_t key(const Voxel& v) { return v.word & kKeyMask; }
  static int min_z_step(const Voxel& v) { return static_cast<int>((v.word >> 42) & 0xFF); }
  static int bins_seen(const Voxel& v) { return static_cast<int>((v.word >> 50) & 0x7F); }
  static int span_bins(const Voxel& v) { return static_cast<int>(v.word >> 57); }

  // kNoKey for a point beyond the keys' reach (8,190 voxels from the sensor per axis).
  std::uint64_t key_of(float x, float y, float z) const;
  // The same from the voxel's indices (floor of coordinate / voxel_m) as doubles.
  static std::uint64_t key_of_cell(double fx, double fy, double fz);
  template <typename T>  // Table or const Table
  static auto probe(T& t, std::uint64_t key) -> decltype(&t[0]);
  // The voxel of key, in the table or (while one is moved) still in the old one; nullptr: none.
  const Voxel* find(std::uint64_t key) const;
  // The same for writing: a voxel still in the old table moves to the new one first.
  Voxel* find_or_move(std::uint64_t key);
  Voxel& insert_new(std::uint64_t key);
  Voxel& place(const Voxel& v);  // into the table, not counted (it was counted when it moved)
  bool static_voxel(const Voxel& v) const;
  bool forgotten(const Voxel& v, std::uint32_t newest) const;
  double decay(std::uint32_t bins) const;
  std::uint32_t bin_of(TimeNs t);
  void make_room();
  void prepare_room();
  void move_some(std::size_t slots);
  void rebuild_ground() const;
  template <typename Pred>
  bool in_or_next_to(const Eigen::Vector3f& p, Pred holds) const;

  StaticSceneConfig c_;
  double inv_voxel_;
  TimeNs bin_ns_;
  double lambda_;                 // forgetting per bin
  std::vector<double> decay_of_;  // lambda^k for small k
  bool started_ = false;
  TimeNs origin_ns_ = 0;      // sensor time of bin 0
  std::uint32_t newest_ = 0;  // newest bin learnt
  // The bin of the last time looked up, and the times that fall in it.
  bool cached_bin_valid_ = false;
  std::uint32_t cached_bin_ = 0;
  TimeNs cached_bin_start_ = 0;
  // Making room moves the voxels not yet forgotten into a new table a slice per learn() call, so
  // that no call pays for the whole table: until the old table is empty, a voxel is looked up in
  // both, and the old table's voxels count as forgotten or not as of the bin room was made in.
  Table table_;
  Table old_;                     // being moved; empty: none
  std::size_t old_next_ = 0;      // its next slot to move
  std::uint32_t old_newest_ = 0;  // newest_ when room was made
  std::size_t size_ = 0;          // voxels kept, those still in the old table included
  // The table making room will likely ask for (grown as the last time), cleared a slice per
  // learn() call ahead of it: making room then finds its memory in place.
  Table next_;
  std::size_t growth_ = 4;  // the last time room was made: new size / old size
  std::size_t size_at_prepare_ = 0;
  std::uint64_t dropped_ = 0;  // new voxels refused at the size bound
  // Ground: xy cell -> lowest static z, rebuilt when asked a bin or more after the last build;
  // a hashed table of cells (kNoKey: none), at most a quarter full.
  mutable std::vector<std::pair<std::uint64_t, float>> ground_cells_;
  mutable std::uint32_t ground_bin_ = 0;
  mutable bool ground_valid_ = false;
};

}  // namespace uavtrack::core
