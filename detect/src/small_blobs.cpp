#include "uavtrack/detect/small_blobs.hpp"

#include <algorithm>

namespace uavtrack::detect {

namespace {

// Grows the blob of (u0, v0) by a flood fill over the 8 neighbours, clearing each pixel taken;
// its pixels are left in `blob` as (column, row) pairs.
void grow(Raster<std::uint8_t>& pixels, int u0, int v0, std::vector<int>& blob) {
  const int w = pixels.width(), h = pixels.height();
  blob.clear();
  blob.push_back(u0);
  blob.push_back(v0);
  pixels.at(v0, u0) = 0;
  for (std::size_t next = 0; next < blob.size(); next += 2) {
    const int u = blob[next], v = blob[next + 1];
    const int u_lo = std::max(u - 1, 0), u_hi = std::min(u + 1, w - 1);
    for (int nv = std::max(v - 1, 0); nv <= std::min(v + 1, h - 1); ++nv) {
      std::uint8_t* row = pixels.row(nv);
      for (int nu = u_lo; nu <= u_hi; ++nu) {
        if (row[nu] == 0) continue;
        row[nu] = 0;
        blob.push_back(nu);
        blob.push_back(nv);
      }
    }
  }
}

// Grows the blob of (u, v), and keeps it when it is small.
void take_blob(Raster<std::uint8_t>& pixels, int u, int v, int max_area, SmallBlobs& out) {
  grow(pixels, u, v, out.pixels);
  if (static_cast<int>(out.pixels.size() / 2) > max_area) return;
  int x0 = u, y0 = v, x1 = u, y1 = v;
  for (std::size_t k = 0; k < out.pixels.size(); k += 2) {
    const int pu = out.pixels[k], pv = out.pixels[k + 1];
    x0 = std::min(x0, pu);
    x1 = std::max(x1, pu);
    y0 = std::min(y0, pv);
    y1 = std::max(y1, pv);
    out.mask.at(pv, pu) = 255;
  }
  out.boxes.push_back({x0, y0, x1 - x0 + 1, y1 - y0 + 1});
}

}  // namespace

void find_small_blobs(Raster<std::uint8_t>& pixels, int max_area, SmallBlobs& out) {
  const int w = pixels.width(), h = pixels.height();
  out.mask.assign(h, w, 0);
  out.boxes.clear();
  // Block by block: the blob found first is the one whose first block comes first.
  for (int v = 0; v < h; v += 2) {
    const std::uint8_t* top = pixels.row(v);
    const std::uint8_t* bottom = v + 1 < h ? pixels.row(v + 1) : nullptr;
    for (int u = 0; u < w; u += 2) {
      const bool right = u + 1 < w;
      if (top[u] != 0) take_blob(pixels, u, v, max_area, out);
      if (right && top[u + 1] != 0) take_blob(pixels, u + 1, v, max_area, out);
      if (!bottom) continue;
      if (bottom[u] != 0) take_blob(pixels, u, v + 1, max_area, out);
      if (right && bottom[u + 1] != 0) take_blob(pixels, u + 1, v + 1, max_area, out);
    }
  }
}

}  // namespace uavtrack::detect
