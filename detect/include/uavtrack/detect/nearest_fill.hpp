#pragma once
// Nearest-neighbour inpainting of an 8-bit image: every hole pixel takes the value of the nearest
// pixel that is not a hole, by exact Euclidean distance between pixel centres (of equally near
// pixels, one is taken). It runs a separable distance transform that carries the source's
// position: the nearest source row per column, then along each row either a widening search
// (when the holes have sources close by) or the lower envelope of parabolas (linear in the row's
// width whatever the distances). It works over a window around the pixels to fill, grown until no
// pixel outside it can be nearer; cost is about linear in the window's area.

#include <cstdint>
#include <vector>

#include "uavtrack/detect/pixel_rect.hpp"
#include "uavtrack/detect/raster.hpp"

namespace uavtrack::detect {

// Scratch buffers of fill_nearest, kept between calls so that a call allocates nothing.
struct NearestFillWorkspace {
  std::vector<std::int16_t>
      source_row;                      // per window pixel: row of the nearest source in its column
  std::vector<std::int16_t> sweep;     // per window column: the last source row met by a sweep
  std::vector<std::int16_t> g2, best;  // one row: squared column distances, best near one ...
  std::vector<std::int8_t> offset;     // ... and the column offset it came from
  std::vector<int> far_holes;          // one row's holes without a source near by
  std::vector<int> envelope_column;    // lower envelope of one row: its parabolas' columns ...
  std::vector<long long> envelope_height;  // ... and their g^2 + c^2
};

// image and holes: of the same size; holes is non-zero where a pixel is to be filled. Fills the
// holes inside `target` (clipped to the image); pixels outside it keep their value. Holes stay as
// they are when the image has no pixel that is not a hole.
void fill_nearest(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& holes,
                  const PixelRect& target, NearestFillWorkspace& workspace);
// The same over the whole image.
void fill_nearest(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& holes,
                  NearestFillWorkspace& workspace);

}  // namespace uavtrack::detect
