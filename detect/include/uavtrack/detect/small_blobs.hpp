#pragma once
// The small blobs of a mask: 8-connected groups of its non-zero pixels with at most a given
// number of pixels, each with its bounding box. The range image's speck removal inpaints them.

#include <cstdint>
#include <vector>

#include "uavtrack/detect/pixel_rect.hpp"
#include "uavtrack/detect/raster.hpp"

namespace uavtrack::detect {

struct SmallBlobs {
  Raster<std::uint8_t> mask;     // 255 on every pixel of a small blob, 0 elsewhere
  std::vector<PixelRect> boxes;  // one per small blob, in the order described below
  std::vector<int> pixels;       // scratch: the pixels of the blob being grown, (u, v) pairs
};

// Finds the blobs of `pixels` (non-zero: in a blob) with at most max_area pixels. `pixels` is
// scratch: it comes back all zero. The boxes are in the order of the first 2 x 2 block (row pairs
// from the top, then left to right) holding a pixel of the blob, which is the order in which
// OpenCV's block-based labelling numbers them: the speck removal inpaints in the same order.
void find_small_blobs(Raster<std::uint8_t>& pixels, int max_area, SmallBlobs& out);

}  // namespace uavtrack::detect
