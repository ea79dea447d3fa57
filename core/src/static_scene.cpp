#include "uavtrack/core/static_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace uavtrack::core {

namespace {

constexpr std::size_t kInitialCapacity = std::size_t{1} << 14;
constexpr std::size_t kMaxCapacity = std::size_t{1} << 21;  // 32 MB: about a million voxels
constexpr std::int64_t kAxisReach = 8190;                   // voxel indices kept, per axis
constexpr int kDecayTable = 4096;                           // bins of precomputed forgetting
// A voxel whose count has fallen below this (unseen for about five memory times) is dropped
// when the table needs room.
constexpr double kForgotten = 0.01;
constexpr int kGroundBins = 3;  // a voxel is ground evidence once it held points in this many bins
constexpr int kRepeatSpanBins = 10;  // seen_repeatedly: first and newest bin this far apart

std::uint64_t mix(std::uint64_t k) {  // a 64-bit finaliser: neighbouring voxels far apart
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}

std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto axis = [](std::int64_t i) { return static_cast<std::uint64_t>(i + 8192) & 0x3FFF; };
  return axis(x) | (axis(y) << 14) | (axis(z) << 28);
}

std::int64_t unpack(std::uint64_t key, int shift) {
  return static_cast<std::int64_t>((key >> shift) & 0x3FFF) - 8192;
}

// std::floor, without the library call that a target without SSE4.1 makes of it (only the sign of
// a zero may differ, which no use below sees).
double floor_of(double v) {
  if (!(std::abs(v) < 4503599627370496.0)) return std::floor(v);  // 2^52: integral, inf or NaN
  const double t = static_cast<double>(static_cast<std::int64_t>(v));
  return t > v ? t - 1.0 : t;
}

}  // namespace

ConfigErrors validate(const StaticSceneConfig& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".voxel_m", c.voxel_m, 0.05, 5.0);
  check_range(e, prefix + ".bin_s", c.bin_s, 0.001, 10.0);
  check_range(e, prefix + ".memory_s", c.memory_s, c.bin_s, 1e5);
  check_range(e, prefix + ".static_fraction", c.static_fraction, 0.01, 1.0);
  check_range(e, prefix + ".ready_s", c.ready_s, 0.0, 1e4);
  check_range(e, prefix + ".ground_cell_m", c.ground_cell_m, 0.1, 20.0);
  check_range(e, prefix + ".ground_search_m", c.ground_search_m, 0.0, 50.0);
  return e;
}

StaticScene::StaticScene(const StaticSceneConfig& config)
    : c_(config),
      inv_voxel_(1.0 / config.voxel_m),
      bin_ns_(std::max<TimeNs>(1, std::llround(config.bin_s * 1e9))),
      lambda_(std::exp(-config.bin_s / config.memory_s)),
      table_(kInitialCapacity) {
  decay_of_.resize(kDecayTable);
  for (int k = 0; k < kDecayTable; ++k)
    decay_of_[static_cast<std::size_t>(k)] = std::pow(lambda_, k);
}

void StaticScene::clear() {
  std::fill(table_.begin(), table_.end(), Voxel{});
  old_ = Table{};
  next_ = Table{};
  size_ = 0;
  started_ = false;
  newest_ = 0;
  ground_valid_ = false;
}

double StaticScene::decay(std::uint32_t bins) const {
  return bins < kDecayTable ? decay_of_[bins] : std::pow(lambda_, static_cast<double>(bins));
}

double StaticScene::learnt_s() const {
  return started_ ? static_cast<double>(newest_ + 1) * c_.bin_s : 0.0;
}

std::uint64_t StaticScene::key_of(float x, float y, float z) const {
  return key_of_cell(floor_of(x * inv_voxel_), floor_of(y * inv_voxel_), floor_of(z * inv_voxel_));
}

std::uint64_t StaticScene::key_of_cell(double fx, double fy, double fz) {
  const double reach = static_cast<double>(kAxisReach);
  if (!(std::abs(fx) <= reach && std::abs(fy) <= reach && std::abs(fz) <= reach)) return kNoKey;
  return pack(static_cast<std::int64_t>(fx), static_cast<std::int64_t>(fy),
              static_cast<std::int64_t>(fz));
}

template <typename T>
auto StaticScene::probe(T& t, std::uint64_t k) -> decltype(&t[0]) {
  const std::size_t mask = t.size() - 1;
  for (std::size_t s = mix(k) & mask;; s = (s + 1) & mask) {
    auto& v = t[s];
    if (key(v) == k) return &v;
    if (v.word == kFree) return nullptr;
  }
}

const StaticScene::Voxel* StaticScene::find(std::uint64_t k) const {
  if (const Voxel* v = probe(table_, k)) return v;
  if (old_.empty()) return nullptr;
  const Voxel* v = probe(old_, k);
  return v != nullptr && !forgotten(*v, old_newest_) ? v : nullptr;
}

StaticScene::Voxel* StaticScene::find_or_move(std::uint64_t k) {
  if (Voxel* v = probe(table_, k)) return v;
  if (old_.empty()) return nullptr;
  Voxel* v = probe(old_, k);
  if (v == nullptr) return nullptr;
  const Voxel moved = *v;
  v->word = kNoKey;  // moved (or dropped): lookups in the old table go on past it
  return forgotten(moved, old_newest_) ? nullptr : &place(moved);
}

StaticScene::Voxel& StaticScene::place(const Voxel& v) {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t s = mix(key(v)) & mask;; s = (s + 1) & mask)
    if (table_[s].word == kFree) return table_[s] = v;
}

StaticScene::Voxel& StaticScene::insert_new(std::uint64_t k) {
  ++size_;
  return place(Voxel{k, 0.0F, 0});
}

bool StaticScene::forgotten(const Voxel& v, std::uint32_t newest) const {
  return v.score * decay(newest - std::min(newest, v.last_bin)) < kForgotten;
}

void StaticScene::make_room() {
  // The voxels long forgotten are dropped; the table grows (to four times the voxels kept) only
  // when the scene itself has grown. Here the table is read once and the new one cleared; moving
  // the voxels, the most work, is spread over the next learn() calls (move_some).
  move_some(old_.size());  // room made before is finished first
  std::size_t live = 0;
  for (const Voxel& v : table_)
    if (v.word != kFree && !forgotten(v, newest_)) ++live;
  std::size_t capacity = table_.size();
  while (capacity < kMaxCapacity && capacity < 4 * (live + 1)) capacity *= 2;
  if (2 * (live + 1) > capacity) return;  // at the bound: learn refuses new voxels
  growth_ = capacity / table_.size();
  Table fresh = next_.capacity() == capacity ? std::move(next_) : Table();
  next_ = Table();
  fresh.resize(capacity);  // what prepare_room has not cleared yet
  old_ = std::exchange(table_, std::move(fresh));
  old_next_ = 0;
  old_newest_ = newest_;
  size_ = live;
  ground_valid_ = false;
}

void StaticScene::prepare_room() {
  // From a quarter full on, in slices paced by the voxels added since the last call, so that the
  // table is ready when the old one is half full (the first touch of memory is costly).
  const std::size_t added = size_ - std::min(size_, size_at_prepare_);
  size_at_prepare_ = size_;
  if (!c_.clear_ahead || !old_.empty() || 4 * size_ < table_.size()) return;
  const std::size_t want = std::min(kMaxCapacity, growth_ * table_.size());
  if (next_.capacity() != want) {
    next_ = Table();
    next_.reserve(want);
  }
  const std::size_t left = want - next_.size();
  const std::size_t room = table_.size() / 2 - std::min(table_.size() / 2, size_);
  const std::size_t slice =
      std::max<std::size_t>(1024, 2 * left * added / std::max<std::size_t>(1, room));
  next_.resize(std::min(want, next_.size() + slice));
}

void StaticScene::move_some(std::size_t slots) {
  if (old_.empty()) return;
  const std::size_t end = std::min(old_.size(), old_next_ + slots);
  for (; old_next_ < end; ++old_next_) {
    const Voxel& v = old_[old_next_];
    if (v.word != kFree && v.word != kNoKey && !forgotten(v, old_newest_)) place(v);
  }
  if (old_next_ == old_.size()) old_ = Table{};
}

std::uint32_t StaticScene::bin_of(TimeNs t) {
  // Most points fall in the bin of the point before them.
  if (started_ && cached_bin_valid_ &&
      static_cast<std::uint64_t>(t) - static_cast<std::uint64_t>(cached_bin_start_) <
          static_cast<std::uint64_t>(bin_ns_))
    return cached_bin_;
  if (!started_) {
    started_ = true;
    origin_ns_ = t - t % bin_ns_;
    newest_ = 0;
  }
  TimeNs rel = t - origin_ns_;
  if (rel < -bin_ns_) {
    // The sensor clock restarted: continue the bins from the newest one.
    origin_ns_ = t - static_cast<TimeNs>(newest_) * bin_ns_;
    rel = t - origin_ns_;
  }
  const auto bin = static_cast<std::uint32_t>(std::clamp<TimeNs>(rel / bin_ns_, 0, 0x7FFFFFFF));
  newest_ = std::max(newest_, bin);
  // The times that give this bin from here on, without a restart (and bin 0 from rel >= 0 only).
  cached_bin_valid_ = rel >= 0 && bin < 0x7FFFFFFF;
  cached_bin_ = bin;
  cached_bin_start_ = origin_ns_ + static_cast<TimeNs>(bin) * bin_ns_;
  return bin;
}

void StaticScene::learn(std::span<const Point> points, const ExclusionZone* except) {
  const float ex = except ? static_cast<float>(except->centre.x()) : 0.0F;
  const float ey = except ? static_cast<float>(except->centre.y()) : 0.0F;
  const float ez = except ? static_cast<float>(except->centre.z()) : 0.0F;
  const float er2 = except ? static_cast<float>(except->radius_m * except->radius_m) : -1.0F;
  // A slice of the table being moved, more than the points can add: the move ends before the new
  // table fills up.
  move_some(8 * points.size() + 4096);
  prepare_room();
  std::uint64_t last_key = kNoKey;
  std::uint32_t last_bin = 0;
  // In chunks: first the voxel keys of the points to learn (nothing but arithmetic), then the
  // points in order as one at a time, each voxel's slot fetched a few points ahead (the table is
  // larger than the caches and the points jump around it).
  struct Learnable {
    std::uint64_t key;  // kNoKey beyond the keys' reach (its time still counts)
    std::uint32_t index;
    std::uint8_t step;  // height in the voxel, 1/255 of it
  };
  constexpr std::size_t kChunk = 64, kAhead = 6;
  std::array<Learnable, kChunk> chunk;
  for (std::size_t i = 0; i < points.size();) {
    std::size_t n = 0;
    for (; i < points.size() && n < kChunk; ++i) {
      const Point& p = points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;
      const float dx = p.x - ex, dy = p.y - ey, dz = p.z - ez;
      if (dx * dx + dy * dy + dz * dz <= er2) continue;
      const double fz = floor_of(p.z * inv_voxel_);
      const std::uint64_t k =
          key_of_cell(floor_of(p.x * inv_voxel_), floor_of(p.y * inv_voxel_), fz);
      const double bottom = fz / inv_voxel_;
      const int step = std::clamp(static_cast<int>((p.z - bottom) * inv_voxel_ * 255.0), 0, 255);
      chunk[n++] = {k, static_cast<std::uint32_t>(i), static_cast<std::uint8_t>(step)};
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (j + kAhead < n && chunk[j + kAhead].key != kNoKey)
        __builtin_prefetch(&table_[mix(chunk[j + kAhead].key) & (table_.size() - 1)], 1);
      const Learnable& l = chunk[j];
      const std::uint32_t bin = bin_of(points[l.index].t_ns);
      const std::uint64_t k = l.key;
      if (k == kNoKey) continue;
      // Consecutive points often fall in one voxel in one bin: nothing more to count.
      if (k == last_key && bin == last_bin) continue;
      Voxel* found = find_or_move(k);
      if (found == nullptr) {
        if (2 * (size_ + 1) > table_.size()) {
          make_room();
          if (2 * (size_ + 1) > table_.size()) {
            ++dropped_;
            continue;
          }
        }
        found = &insert_new(k);
      }
      Voxel& v = *found;
      const int step = l.step;
      int seen = bins_seen(v), low = min_z_step(v), span = span_bins(v);
      if (seen == 0) {
        low = step;
      } else if (bin > v.last_bin) {
        span = static_cast<int>(std::min<std::uint32_t>(127, span + (bin - v.last_bin)));
      }
      if (seen == 0 || bin > v.last_bin) {
        v.score = static_cast<float>(v.score * decay(bin - std::min(bin, v.last_bin)) + 1.0);
        v.last_bin = bin;
        seen = std::min(127, seen + 1);
      }
      low = std::min(low, step);
      v.word = key(v) | (static_cast<std::uint64_t>(low) << 42) |
               (static_cast<std::uint64_t>(seen) << 50) | (static_cast<std::uint64_t>(span) << 57);
      last_key = k;
      last_bin = bin;
    }
  }
}

bool StaticScene::static_voxel(const Voxel& v) const {
  // Compared with a voxel that held points in every bin since the model started.
  const std::uint32_t observed = newest_ + 1;
  const double full = (1.0 - decay(observed)) / (1.0 - lambda_);
  return v.score * decay(newest_ - std::min(newest_, v.last_bin)) >= c_.static_fraction * full;
}

bool StaticScene::is_static(const Eigen::Vector3f& p) const {
  if (!ready()) return false;
  const std::uint64_t k = key_of(p.x(), p.y(), p.z());
  if (k == kNoKey) return false;
  const Voxel* v = find(k);
  return v != nullptr && static_voxel(*v);
}

template <typename Pred>
bool StaticScene::in_or_next_to(const Eigen::Vector3f& p, Pred holds) const {
  const std::uint64_t k = key_of(p.x(), p.y(), p.z());
  if (k == kNoKey) return false;
  const std::int64_t x = unpack(k, 0), y = unpack(k, 14), z = unpack(k, 28);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const Voxel* v = find(pack(x + dx, y + dy, z + dz));
        if (v != nullptr && holds(*v)) return true;
      }
  return false;
}

bool StaticScene::near_static(const Eigen::Vector3f& p) const {
  if (!ready()) return false;
  return in_or_next_to(p, [this](const Voxel& v) { return static_voxel(v); });
}

bool StaticScene::seen_repeatedly(const Eigen::Vector3f& p) const {
  return in_or_next_to(
      p, [](const Voxel& v) { return bins_seen(v) >= 2 && span_bins(v) >= kRepeatSpanBins; });
}

int StaticScene::bins_seen_at(const Eigen::Vector3f& p) const {
  const std::uint64_t k = key_of(p.x(), p.y(), p.z());
  if (k == kNoKey) return 0;
  const Voxel* v = find(k);
  return v != nullptr ? bins_seen(*v) : 0;
}

void StaticScene::forget(const Eigen::Vector3d& centre, double radius_m) {
  if (!centre.allFinite() || !(radius_m >= 0.0) || radius_m > 100.0) return;
  const auto lo = [&](double c) {
    return static_cast<std::int64_t>(std::floor((c - radius_m) * inv_voxel_));
  };
  const auto hi = [&](double c) {
    return static_cast<std::int64_t>(std::floor((c + radius_m) * inv_voxel_));
  };
  // Emptied in place (not removed): the probe chains of the table stay intact.
  for (std::int64_t x = lo(centre.x()); x <= hi(centre.x()); ++x)
    for (std::int64_t y = lo(centre.y()); y <= hi(centre.y()); ++y)
      for (std::int64_t z = lo(centre.z()); z <= hi(centre.z()); ++z) {
        if (std::max({std::abs(x), std::abs(y), std::abs(z)}) > kAxisReach) continue;
        const std::uint64_t k = pack(x, y, z);
        Voxel* v = find_or_move(k);  // in the table, as if room had been made all at once
        if (v == nullptr) continue;
        v->score = 0.0F;
        v->word = k;  // no bins seen, no height
      }
  ground_valid_ = false;
}

namespace {
using GroundCell = std::pair<std::uint64_t, float>;  // xy cell key, lowest z

// Keeps the lower z of cell g in a table at most a quarter full; count: cells held.
void add_ground_cell(std::vector<GroundCell>& cells, std::size_t& count, std::uint64_t g, float z,
                     std::uint64_t none) {
  if (4 * (count + 1) > cells.size()) {  // twice the size, every cell again
    std::vector<GroundCell> old(2 * cells.size(), {none, 0.0F});
    std::swap(old, cells);
    count = 0;
    for (const auto& [h, w] : old)
      if (h != none) add_ground_cell(cells, count, h, w, none);
  }
  const std::size_t mask = cells.size() - 1;
  for (std::size_t s = mix(g) & mask;; s = (s + 1) & mask) {
    GroundCell& cell = cells[s];
    if (cell.first == none) {
      cell = {g, z};
      ++count;
      return;
    }
    if (cell.first == g) {
      cell.second = std::min(cell.second, z);
      return;
    }
  }
}
}  // namespace

void StaticScene::rebuild_ground() const {
  // The lowest per cell, in a hashed table kept between rebuilds: once it has grown to the
  // ground's size, a rebuild touches no new memory.
  if (ground_cells_.empty()) ground_cells_.resize(16);
  std::fill(ground_cells_.begin(), ground_cells_.end(), GroundCell{kNoKey, 0.0F});
  std::size_t count = 0;
  const double inv = 1.0 / c_.ground_cell_m;
  // The lowest surface seen again and again: far floor is sampled too sparsely to be static, but
  // it is seen in bin after bin.
  const auto ground_of = [&](const Voxel& v) {
    const std::uint64_t k = key(v);
    const double cx = (static_cast<double>(unpack(k, 0)) + 0.5) * c_.voxel_m;
    const double cy = (static_cast<double>(unpack(k, 14)) + 0.5) * c_.voxel_m;
    const double z = (static_cast<double>(unpack(k, 28)) + min_z_step(v) / 255.0) * c_.voxel_m;
    add_ground_cell(ground_cells_, count,
                    pack(static_cast<std::int64_t>(std::floor(cx * inv)),
                         static_cast<std::int64_t>(std::floor(cy * inv)), 0),
                    static_cast<float>(z), kNoKey);
  };
  for (const Voxel& v : table_)
    if (v.word != kFree && bins_seen(v) >= kGroundBins) ground_of(v);
  for (std::size_t s = old_next_; !old_.empty() && s < old_.size(); ++s) {
    const Voxel& v = old_[s];
    if (v.word != kFree && v.word != kNoKey && bins_seen(v) >= kGroundBins &&
        !forgotten(v, old_newest_))
      ground_of(v);
  }
  ground_bin_ = newest_;
  ground_valid_ = true;
}

bool StaticScene::ground_below(double x, double y, double& z) const {
  if (!ready()) return false;
  // At most once a second of sensor time: the ground changes slowly, the rebuild visits every
  // voxel.
  if (!ground_valid_ || newest_ >= ground_bin_ + static_cast<std::uint32_t>(
                                                     std::max(1.0, std::round(1.0 / c_.bin_s))))
    rebuild_ground();
  const double inv = 1.0 / c_.ground_cell_m;
  const auto cx = static_cast<std::int64_t>(std::floor(x * inv));
  const auto cy = static_cast<std::int64_t>(std::floor(y * inv));
  const auto r = static_cast<std::int64_t>(std::ceil(c_.ground_search_m * inv));
  const std::size_t mask = ground_cells_.size() - 1;
  bool found = false;
  for (std::int64_t i = -r; i <= r; ++i)
    for (std::int64_t j = -r; j <= r; ++j) {
      const std::uint64_t g = pack(cx + i, cy + j, 0);
      for (std::size_t s = mix(g) & mask;; s = (s + 1) & mask) {
        const auto& cell = ground_cells_[s];
        if (cell.first == kNoKey) break;
        if (cell.first != g) continue;
        if (!found || cell.second < z) z = cell.second;
        found = true;
        break;
      }
    }
  return found;
}

}  // namespace uavtrack::core
