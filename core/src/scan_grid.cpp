#include "uavtrack/core/scan_grid.hpp"

#include <bit>

namespace uavtrack::core {

namespace {
constexpr std::int64_t kAxisBias = std::int64_t{1} << 20;  // 21 bits per axis, signed indices
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << 21) - 1;
// Points a grid makes room for at least, so that scans of varying size settle without reallocating.
constexpr std::size_t kMinCapacity = 1024;

std::uint64_t mix(std::uint64_t k) {  // a 64-bit finaliser: spreads neighbouring cells apart
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}
}  // namespace

ScanGrid::ScanGrid(double cell_size_m) : cell_(cell_size_m), inv_cell_(1.0 / cell_size_m) {}

std::uint64_t ScanGrid::pack(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  const auto axis = [](std::int64_t i) {
    return static_cast<std::uint64_t>(i + kAxisBias) & kAxisMask;
  };
  return axis(ix) | (axis(iy) << 21) | (axis(iz) << 42);
}

const ScanGrid::Cell* ScanGrid::find(std::uint64_t key) const {
  const std::size_t mask = mask_;
  for (std::size_t s = mix(key) & mask;; s = (s + 1) & mask) {
    const Cell& c = table_[s];
    if (c.generation != generation_) return nullptr;
    if (c.key == key) return &c;
  }
}

ScanGrid::Cell& ScanGrid::find_or_insert(std::uint64_t key) {
  const std::size_t mask = mask_;
  for (std::size_t s = mix(key) & mask;; s = (s + 1) & mask) {
    Cell& c = table_[s];
    if (c.generation != generation_) {
      c = Cell{key, generation_, 0, 0};
      used_slots_.push_back(static_cast<std::uint32_t>(s));
      return c;
    }
    if (c.key == key) return c;
  }
}

void ScanGrid::build(std::span<const Point> points) {
  // Load factor at most 1/4 (short probe runs). The table's memory is kept for the largest scan
  // seen (at least kMinCapacity); cells of earlier builds carry older generations and read empty.
  const std::size_t want = std::bit_ceil(std::max<std::size_t>(16, 4 * points.size()));
  if (table_.size() < want) {
    table_.assign(std::bit_ceil(4 * std::max(kMinCapacity, points.size())), Cell{});
    generation_ = 0;
  }
  mask_ = want - 1;
  if (++generation_ == 0) {  // wrapped: clear once every 2^32 builds
    table_.assign(table_.size(), Cell{});
    generation_ = 1;
  }
  used_slots_.clear();
  if (points_.capacity() < points.size()) {  // headroom: scans vary in size from one to the next
    const std::size_t room = 2 * std::max(kMinCapacity, points.size());
    points_.reserve(room);
    slot_of_.reserve(room);
    used_slots_.reserve(room);
  }
  slot_of_.resize(points.size());
  points_.resize(points.size());

  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    Cell& c = find_or_insert(pack(index_of(p.x), index_of(p.y), index_of(p.z)));
    ++c.count;
    slot_of_[i] = static_cast<std::uint32_t>(&c - table_.data());
  }
  std::uint32_t offset = 0;
  for (const std::uint32_t s : used_slots_) {
    table_[s].begin = offset;
    offset += table_[s].count;
    table_[s].count = 0;  // refilled below as the write cursor
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    Cell& c = table_[slot_of_[i]];
    points_[c.begin + c.count++] = points[i];
  }
}

}  // namespace uavtrack::core
