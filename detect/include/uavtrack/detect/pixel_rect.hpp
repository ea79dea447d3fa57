#pragma once
// A rectangle of image pixels: left, top, width, height (x right, y down).

#include <algorithm>

namespace uavtrack::detect {

struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  bool empty() const { return width <= 0 || height <= 0; }
  int area() const { return empty() ? 0 : width * height; }
  bool contains(int u, int v) const { return u >= x && u < x + width && v >= y && v < y + height; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// The pixels in both; an empty rectangle (all zero) when none.
inline PixelRect operator&(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width);
  const int y1 = std::min(a.y + a.height, b.y + b.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace uavtrack::detect
