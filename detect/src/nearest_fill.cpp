#include "uavtrack/detect/nearest_fill.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace uavtrack::detect {

namespace {
// Column sweep sentinels: a row this far from every real row means "no source in this column".
constexpr int kNoSource = 16384;
constexpr std::int16_t kNoneAbove = -kNoSource;
constexpr std::int16_t kNoneBelow = std::numeric_limits<std::int16_t>::max();

struct WindowFill {
  long long worst_d2 = 0;  // largest squared distance from a filled hole to its source
  bool complete = true;    // false: some hole in the target found no source in the window
};

// One row of the row pass: the column distances g(c) = |y - source_row(c)| of the window's
// columns, and where the nearest source of a hole is.
struct RowSources {
  const std::int16_t* source_row;
  int y, width;
  bool has(int c) const { return std::abs(y - source_row[c]) < kNoSource; }
  int g(int c) const { return std::abs(y - source_row[c]); }
};
struct Nearest {
  int column = -1;  // -1: none in the window
  long long d2 = 0;
};

// Nearest source by widening search: start from the hole's own column and stop once the
// columns left to look at lie farther than the best found. Cost grows with the distance to the
// nearest source, so it suits rows whose holes have a source close by.
Nearest nearest_by_search(const RowSources& row, int x) {
  long long best = std::numeric_limits<long long>::max();
  int arg = -1;
  const auto consider = [&](int c, long long dx2) {
    if (!row.has(c)) return;
    const long long g = row.g(c);
    if (dx2 + g * g < best) {
      best = dx2 + g * g;
      arg = c;
    }
  };
  consider(x, 0);
  for (int dx = 1; static_cast<long long>(dx) * dx < best; ++dx) {
    const bool left = x - dx >= 0, right = x + dx < row.width;
    if (!left && !right) break;
    const long long dx2 = static_cast<long long>(dx) * dx;
    if (left) consider(x - dx, dx2);
    if (right) consider(x + dx, dx2);
  }
  return {arg, arg < 0 ? 0 : best};
}

// Lower envelope of the parabolas (x - c)^2 + g(c)^2 over the columns c with a source: for the
// row's holes at once, in time linear in the row's width whatever the distances. All in integers.
class Envelope {
 public:
  Envelope(const RowSources& row, NearestFillWorkspace& ws)
      : column_(ws.envelope_column), height_(ws.envelope_height) {
    column_.resize(static_cast<std::size_t>(row.width));
    height_.resize(static_cast<std::size_t>(row.width));
    for (int c = 0; c < row.width; ++c) {
      if (!row.has(c)) continue;
      const long long g = row.g(c);
      const long long h = g * g + static_cast<long long>(c) * c;
      // Drop the last parabola while the new one undercuts it where it starts being lowest.
      while (k_ >= 1 && (h - height_[k_]) * (column_[k_] - column_[k_ - 1]) <=
                            (height_[k_] - height_[k_ - 1]) * (c - column_[k_]))
        --k_;
      ++k_;
      column_[k_] = c;
      height_[k_] = h;
    }
  }
  bool empty() const { return k_ < 0; }
  // Queries must come in increasing x.
  int column_at(int x) {
    while (j_ < k_ && height_[j_ + 1] - height_[j_] < 2LL * x * (column_[j_ + 1] - column_[j_]))
      ++j_;
    return column_[j_];
  }

 private:
  std::vector<int>& column_;
  std::vector<long long>& height_;
  int k_ = -1, j_ = 0;
};
// The loops over a row below are written for the compiler's vectoriser (16-bit lanes).

// One step of a column sweep: where a row has a source, that row becomes the sweep's last one.
void sweep_row(std::int16_t* __restrict last, const std::uint8_t* __restrict hole, int n,
               std::int16_t y) {
  for (int x = 0; x < n; ++x) last[x] = hole[x] != 0 ? last[x] : y;
}
// Of the source above (in `nearest`) and the one below (`below`), the nearer, the upper on a tie.
// In 16 bits: the sentinels are chosen so that no difference overflows.
void keep_nearer(std::int16_t* __restrict nearest, const std::int16_t* __restrict below, int n,
                 std::int16_t y) {
  for (int x = 0; x < n; ++x) {
    const auto down = static_cast<std::int16_t>(below[x] - y);
    const auto up = static_cast<std::int16_t>(y - nearest[x]);
    nearest[x] = down < up ? below[x] : nearest[x];
  }
}

// Near search over a whole row at once: the squared column distances g(c)^2 (capped), then per
// pixel the best of the columns within kNear, and which offset it came from. A best of at most
// (kNear + 1)^2 cannot be beaten by a farther column.
constexpr int kNear = 3;
constexpr std::int16_t kFarG = 127;  // g is capped here, so that g^2 + kNear^2 fits 16 bits
constexpr int kSureD2 = (kNear + 1) * (kNear + 1);

void squared_column_distance(std::int16_t* __restrict g2, const std::int16_t* __restrict rows,
                             int n, std::int16_t y) {
  for (int x = 0; x < n; ++x) {
    auto d = static_cast<std::int16_t>(y - rows[x]);
    d = d < 0 ? static_cast<std::int16_t>(-d) : d;
    d = d > kFarG ? kFarG : d;
    g2[x] = static_cast<std::int16_t>(d * d);
  }
}
void keep_best(std::int16_t* __restrict best, std::int8_t* __restrict offset,
               const std::int16_t* __restrict g2_shifted, int n, int dx) {
  const auto dx2 = static_cast<std::int16_t>(dx * dx);
  const auto o = static_cast<std::int8_t>(dx);
  for (int x = 0; x < n; ++x) {
    const auto c = static_cast<std::int16_t>(g2_shifted[x] + dx2);
    const bool better = c < best[x];
    best[x] = better ? c : best[x];
    offset[x] = better ? o : offset[x];
  }
}

// Fills the holes inside `target` from the non-hole pixels inside `window` (target within window).
WindowFill fill_window(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& holes,
                       const PixelRect& window, const PixelRect& target, NearestFillWorkspace& ws) {
  const int w = window.width;
  const int ty0 = target.y - window.y, ty1 = ty0 + target.height;
  const int tx0 = target.x - window.x, tx1 = tx0 + target.width;
  const auto hole_row = [&](int y) { return holes.row(window.y + y) + window.x; };

  // Column pass: per pixel of the target rows, the row of the nearest source in its column
  // (a downward and an upward sweep; of two equally near, the one above).
  ws.source_row.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(target.height));
  ws.sweep.assign(static_cast<std::size_t>(w), kNoneAbove);
  std::int16_t* sweep = ws.sweep.data();
  for (int y = 0; y < ty1; ++y) {
    sweep_row(sweep, hole_row(y), w, static_cast<std::int16_t>(y));
    if (y >= ty0)
      std::copy(sweep, sweep + w, ws.source_row.begin() + static_cast<std::ptrdiff_t>(y - ty0) * w);
  }
  std::fill(ws.sweep.begin(), ws.sweep.end(), kNoneBelow);
  for (int y = window.height - 1; y >= ty0; --y) {
    sweep_row(sweep, hole_row(y), w, static_cast<std::int16_t>(y));
    if (y < ty1)
      keep_nearer(ws.source_row.data() + static_cast<std::ptrdiff_t>(y - ty0) * w, sweep, w,
                  static_cast<std::int16_t>(y));
  }

  // Row pass: per hole, the nearest of the column pass's sources along its row; first among the
  // columns within kNear (almost every hole in a range image), then for the rest by a widening
  // search or the lower envelope.
  WindowFill result;
  const auto nw = static_cast<std::size_t>(w);
  ws.g2.assign(nw + 2 * kNear, static_cast<std::int16_t>(kFarG * kFarG));
  ws.best.resize(nw);
  ws.offset.resize(nw);
  std::int16_t* g2 = ws.g2.data() + kNear;  // kNear far columns on either side
  for (int y = ty0; y < ty1; ++y) {
    const std::uint8_t* hole = hole_row(y);
    if (std::none_of(hole + tx0, hole + tx1, [](std::uint8_t h) { return h != 0; })) continue;
    const RowSources row{ws.source_row.data() + static_cast<std::ptrdiff_t>(y - ty0) * w, y, w};
    squared_column_distance(g2, row.source_row, w, static_cast<std::int16_t>(y));
    std::copy(g2, g2 + w, ws.best.begin());
    std::fill(ws.offset.begin(), ws.offset.end(), std::int8_t{0});
    for (int dx = 1; dx <= kNear; ++dx) {
      keep_best(ws.best.data(), ws.offset.data(), g2 - dx, w, -dx);
      keep_best(ws.best.data(), ws.offset.data(), g2 + dx, w, dx);
    }
    std::uint8_t* out = image.row(window.y + y) + window.x;
    const auto take = [&](int x, int c) {
      const int r = row.source_row[c];
      const long long d2 =
          static_cast<long long>(x - c) * (x - c) + static_cast<long long>(y - r) * (y - r);
      result.worst_d2 = std::max(result.worst_d2, d2);
      out[x] = image.row(window.y + r)[window.x + c];
    };
    ws.far_holes.clear();
    long long search_cost = 0;  // about g(x) steps per hole; the envelope a few per column
    for (int x = tx0; x < tx1; ++x) {
      if (hole[x] == 0) continue;
      if (ws.best[static_cast<std::size_t>(x)] <= kSureD2) {
        take(x, x + ws.offset[static_cast<std::size_t>(x)]);
        continue;
      }
      ws.far_holes.push_back(x);
      search_cost += row.has(x) ? row.g(x) + 1 : w;
    }
    if (ws.far_holes.empty()) continue;
    if (search_cost <= 4LL * w) {
      for (const int x : ws.far_holes) {
        const Nearest n = nearest_by_search(row, x);
        if (n.column < 0)
          result.complete = false;
        else
          take(x, n.column);
      }
      continue;
    }
    Envelope envelope(row, ws);
    if (envelope.empty()) {  // no source in any column of the window
      result.complete = false;
      continue;
    }
    for (const int x : ws.far_holes) take(x, envelope.column_at(x));
  }
  return result;
}
}  // namespace

void fill_nearest(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& holes,
                  const PixelRect& target, NearestFillWorkspace& ws) {
  if (!image.same_size(holes))
    throw std::invalid_argument("fill_nearest: image and holes must be of one size");
  if (image.height() >= kNoSource)
    throw std::invalid_argument("fill_nearest: images of at most 16383 rows");
  const PixelRect all{0, 0, image.width(), image.height()};
  const PixelRect t = target & all;
  if (t.empty()) return;
  // A pixel outside a window grown by m around the target lies at least m + 1 from every target
  // pixel: a source found within that distance is a nearest one.
  for (int margin = 2;; margin *= 2) {
    const PixelRect window =
        PixelRect{t.x - margin, t.y - margin, t.width + 2 * margin, t.height + 2 * margin} & all;
    const WindowFill f = fill_window(image, holes, window, t, ws);
    if (window == all) return;
    if (f.complete && f.worst_d2 <= static_cast<long long>(margin + 1) * (margin + 1)) return;
  }
}

void fill_nearest(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& holes,
                  NearestFillWorkspace& ws) {
  fill_nearest(image, holes, PixelRect{0, 0, image.width(), image.height()}, ws);
}

}  // namespace uavtrack::detect
