#pragma once
// The range image of the paper: integrated scans projected onto an azimuth x elevation grid over
// the field of view. Each pixel is a weighted sum of normalised distance and normalised intensity
// (reflectivity); the points behind every pixel stay reachable, so a box maps back to 3D.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/point.hpp"
#include "uavtrack/detect/box.hpp"
#include "uavtrack/detect/nearest_fill.hpp"
#include "uavtrack/detect/pixel_rect.hpp"
#include "uavtrack/detect/raster.hpp"
#include "uavtrack/detect/small_blobs.hpp"
#include "uavtrack/detect/stable_pixel_sort.hpp"

namespace uavtrack::detect {

struct RangeImageConfig {
  int width = 1024;         // pixels across the horizontal FoV
  int height = 275;         // pixels across the vertical FoV
  double fov_h_deg = 81.7;  // Livox Horizon
  double fov_v_deg = 25.1;
  double max_range_m = 40.0;     // points farther are left out
  double distance_weight = 0.1;  // pixel = wd * distance' + wi * intensity' (both in [0, 1])
  double intensity_weight = 0.9;
  bool equalize = true;      // contrast normalisation (histogram equalisation of lit pixels)
  int speck_threshold = 40;  // pixels darker than this (0-255) inside lit areas are specks ...
  int speck_max_area = 4;    // ... when their dark blob has at most this many pixels
  int no_return_value = 0;   // fill of fired directions without a return (sky, background)
  // A (0,0,0) point carries no direction: it takes the direction interpolated between the
  // nearest returns before and after it in stream order, `stride` points apart (the number of
  // interleaved laser lines), when those two are at most max_interpolation_deg apart.
  int zero_neighbour_stride = 1;
  double max_interpolation_deg = 3.0;
};
core::ConfigErrors validate(const RangeImageConfig& c);

// What a build makes: the projected points and the pixel each falls into (all the built-in
// detector reads), or those and the pixels: the 8-bit image, its classes and ranges (what an image
// detector such as YOLO reads). The pixels are most of the cost: the hole fill and the speck
// removal visit every pixel, however few points there are.
enum class RangeImageContent : std::uint8_t { points, pixels };

// What a pixel holds.
enum class PixelClass : std::uint8_t {
  unscanned = 0,  // no ray of the integrated scans went there: filled from neighbours
  no_return = 1,  // rays went there and nothing came back (the sensor's (0,0,0) points)
  lit = 2,        // at least one return within max_range_m
};

struct RangeImageWorkspace;

class RangeImage {
 public:
  // image(), classes() and the point lists; the grid's size comes from config.
  const RangeImageConfig& config() const { return config_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }

  // Built with RangeImageContent::pixels; image(), classes() and range() throw std::logic_error
  // on an image built without them.
  bool has_pixels() const { return has_pixels_; }
  // The final 8-bit image: what a detector looks at.
  const Raster<std::uint8_t>& image() const { return pixels(image_); }
  // Per pixel: its PixelClass, and the nearest range in metres (0 when none).
  const Raster<std::uint8_t>& classes() const { return pixels(classes_); }
  const Raster<float>& range() const { return pixels(range_); }

  // The integrated points that were projected (within max_range_m), in input order.
  std::span<const core::Point> points() const { return points_; }
  // Indices into points() of the returns that fell into one pixel, or into a box (clipped).
  std::span<const std::uint32_t> points_in_pixel(int u, int v) const;
  std::vector<std::uint32_t> points_in_box(const PixelRect& box) const;

  // Pixel of a direction (azimuth atan2(y, x), elevation atan2(z, hypot(x, y))); false outside.
  bool project(float x, float y, float z, int& u, int& v) const;

  core::TimeNs t_ns = 0;  // time of the newest integrated scan

 private:
  friend RangeImage build_range_image(std::span<const core::Point>, std::span<const int>,
                                      const RangeImageConfig&, core::TimeNs, RangeImageWorkspace&,
                                      RangeImageContent);
  template <class T>
  const Raster<T>& pixels(const Raster<T>& m) const {
    if (!has_pixels_) throw_without_pixels();
    return m;
  }
  [[noreturn]] static void throw_without_pixels();
  // The entries [first, last) of the pixels p0 <= p < p1 (row-major pixel numbers).
  std::pair<std::size_t, std::size_t> entries_of(std::size_t p0, std::size_t p1) const;

  RangeImageConfig config_;
  bool has_pixels_ = false;
  Raster<std::uint8_t> image_, classes_;
  Raster<float> range_;
  std::vector<core::Point> points_;
  // One entry per point of points_, sorted by pixel and within a pixel in input order: the
  // point's pixel (row-major) and its index into points_. Sized by the points, not the pixels.
  std::vector<std::uint32_t> pixel_of_entry_;
  std::vector<std::uint32_t> order_;
};

// Scratch buffers of build_range_image, kept between builds so that a detection run allocates
// (and page-faults) no per-pixel buffers. Holds no result; one workspace per thread.
struct RangeImageWorkspace {
  // What the returns of one pixel add up to; one cell per pixel, so that projecting a point
  // touches one place in memory.
  struct Cell {
    float nearest_m = 0.0F;  // nearest return; -1 marks a fired direction without a return
    std::uint32_t reflectivity_sum = 0;
    std::uint32_t count = 0;  // returns within max_range_m
  };
  std::vector<Cell> cells;
  std::vector<int> pixel;                     // per input point: its pixel (project_points)
  std::vector<std::uint32_t> pixel_of_point;  // per point of the image: its pixel, to sort by
  StablePixelSortWorkspace pixel_sort;
  Raster<std::uint8_t> unscanned, dark;
  SmallBlobs specks;
  // An image done with (recycle()): the next build takes over its buffers, so that it allocates
  // (and page-faults) no per-point or per-pixel result buffers either.
  std::optional<RangeImage> spare;
  NearestFillWorkspace fill;
};

// Hands an image no longer read to the workspace, whose next build reuses its buffers.
void recycle(RangeImage&& done, RangeImageWorkspace& workspace);

// Builds the image from the integrated points (the paper: 30 scans). (0,0,0) returns mark fired
// directions without a return; see detect/README.md for how their direction is recovered.
RangeImage build_range_image(std::span<const core::Point> points, const RangeImageConfig& config,
                             core::TimeNs t_ns = 0);
// The same, reusing the workspace's buffers (the result is identical), with the pixels or without.
// Without them, points() and the points per pixel or box are the same as with them.
RangeImage build_range_image(std::span<const core::Point> points, const RangeImageConfig& config,
                             core::TimeNs t_ns, RangeImageWorkspace& workspace,
                             RangeImageContent content = RangeImageContent::pixels);

// The pixel of each point as a build projects it: -1 for none (no direction, outside the field of
// view), -2 - pixel for a return beyond max_range_m. A scan lies in several overlapping images:
// projected once, its pixels serve each of them.
void project_points(std::span<const core::Point> points, const RangeImageConfig& config,
                    std::vector<int>& pixel);
// The same build from the points' pixels as project_points gives them (one per point).
RangeImage build_range_image(std::span<const core::Point> points, std::span<const int> pixel,
                             const RangeImageConfig& config, core::TimeNs t_ns,
                             RangeImageWorkspace& workspace,
                             RangeImageContent content = RangeImageContent::pixels);

}  // namespace uavtrack::detect
