#include "uavtrack/detect/range_image.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "uavtrack/detect/polynomial_atan2.hpp"

namespace uavtrack::detect {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

bool is_zero(const core::Point& p) { return p.x == 0.0F && p.y == 0.0F && p.z == 0.0F; }
bool is_finite(const core::Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
bool has_direction(const core::Point& p) { return is_finite(p) && !is_zero(p); }

// The grid over the field of view: pixel of a direction. One definition for building the image
// and for RangeImage::project, so that both put a point into the same pixel.
struct Grid {
  explicit Grid(const RangeImageConfig& c)
      : width(c.width),
        height(c.height),
        u_per_rad(c.width / (c.fov_h_deg * kDeg)),
        v_per_rad(c.height / (c.fov_v_deg * kDeg)) {}
  bool pixel(double x, double y, double z, int& u, int& v) const {
    const double az = polynomial_atan2(y, x);
    const double el = polynomial_atan2(z, std::sqrt(x * x + y * y));
    const double fu = 0.5 * width - az * u_per_rad;  // column 0 is the left edge (+y)
    const double fv = 0.5 * height - el * v_per_rad;
    if (!(fu >= 0.0 && fu < width && fv >= 0.0 && fv < height)) return false;
    u = static_cast<int>(fu);
    v = static_cast<int>(fv);
    return true;
  }
  int width, height;
  double u_per_rad, v_per_rad;
};

// Histogram equalisation over the lit pixels only (sky would otherwise take half the range).
// Lit pixels map to [1, 255], so that none turns into the sky's 0.
std::array<std::uint8_t, 256> equalisation_lut(const std::array<int, 256>& hist) {
  int n = 0;
  for (const int c : hist) n += c;
  std::array<std::uint8_t, 256> lut{};
  int cumulative = 0;
  for (std::size_t i = 0; i < 256; ++i) {
    cumulative += hist[i];
    lut[i] = static_cast<std::uint8_t>(n == 0 ? i : 1 + (254LL * cumulative) / n);
  }
  return lut;
}

// Isolated dark specks: blobs of pixels darker than speck_threshold (the sky aside) of at most
// speck_max_area pixels, inpainted from their nearest pixels outside every speck.
void remove_specks(Raster<std::uint8_t>& image, const Raster<std::uint8_t>& classes,
                   const RangeImageConfig& config, RangeImageWorkspace& ws) {
  const int w = image.width(), h = image.height();
  ws.dark.create(h, w);
  bool any_dark = false;
  for (int v = 0; v < h; ++v) {
    const auto* px = image.row(v);
    const auto* cls = classes.row(v);
    auto* dark = ws.dark.row(v);
    for (int u = 0; u < w; ++u) {
      const bool d = px[u] < config.speck_threshold &&
                     cls[u] != static_cast<std::uint8_t>(PixelClass::no_return);
      dark[u] = d ? 255 : 0;
      any_dark = any_dark || d;
    }
  }
  if (!any_dark) return;
  find_small_blobs(ws.dark, config.speck_max_area, ws.specks);
  for (const PixelRect& box : ws.specks.boxes) fill_nearest(image, ws.specks.mask, box, ws.fill);
}
}  // namespace

core::ConfigErrors validate(const RangeImageConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "width", c.width, 8, 8192);
  core::check_range(e, "height", c.height, 8, 8192);
  core::check_range(e, "fov_h_deg", c.fov_h_deg, 1.0, 359.0);
  core::check_range(e, "fov_v_deg", c.fov_v_deg, 1.0, 179.0);
  core::check_range(e, "max_range_m", c.max_range_m, 1.0, 1000.0);
  core::check_range(e, "distance_weight", c.distance_weight, 0.0, 1.0);
  core::check_range(e, "intensity_weight", c.intensity_weight, 0.0, 1.0);
  if (c.distance_weight + c.intensity_weight <= 0.0)
    core::check_range(e, "distance_weight + intensity_weight",
                      c.distance_weight + c.intensity_weight, 1e-6, 2.0);
  core::check_range(e, "speck_threshold", c.speck_threshold, 0, 255);
  core::check_range(e, "speck_max_area", c.speck_max_area, 0, 10000);
  core::check_range(e, "no_return_value", c.no_return_value, 0, 255);
  core::check_range(e, "zero_neighbour_stride", c.zero_neighbour_stride, 1, 64);
  core::check_range(e, "max_interpolation_deg", c.max_interpolation_deg, 0.0, 90.0);
  return e;
}

bool RangeImage::project(float x, float y, float z, int& u, int& v) const {
  return Grid(config_).pixel(x, y, z, u, v);
}

void RangeImage::throw_without_pixels() {
  throw std::logic_error("range image: built without its pixels (RangeImageContent::points)");
}

std::pair<std::size_t, std::size_t> RangeImage::entries_of(std::size_t p0, std::size_t p1) const {
  const auto begin = pixel_of_entry_.begin();
  const auto first = std::lower_bound(begin, pixel_of_entry_.end(), p0);
  const auto last = std::lower_bound(first, pixel_of_entry_.end(), p1);
  return {static_cast<std::size_t>(first - begin), static_cast<std::size_t>(last - begin)};
}

std::span<const std::uint32_t> RangeImage::points_in_pixel(int u, int v) const {
  if (u < 0 || v < 0 || u >= width() || v >= height()) return {};
  const auto p =
      static_cast<std::size_t>(v) * static_cast<std::size_t>(width()) + static_cast<std::size_t>(u);
  const auto [first, last] = entries_of(p, p + 1);
  return std::span<const std::uint32_t>(order_).subspan(first, last - first);
}

std::vector<std::uint32_t> RangeImage::points_in_box(const PixelRect& box) const {
  const PixelRect r = box & PixelRect{0, 0, width(), height()};
  std::vector<std::uint32_t> out;
  for (int v = r.y; v < r.y + r.height; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * static_cast<std::size_t>(width());
    const auto [first, last] = entries_of(row + static_cast<std::size_t>(r.x),
                                          row + static_cast<std::size_t>(r.x + r.width));
    out.insert(out.end(), order_.begin() + static_cast<std::ptrdiff_t>(first),
               order_.begin() + static_cast<std::ptrdiff_t>(last));
  }
  return out;
}

void recycle(RangeImage&& done, RangeImageWorkspace& ws) { ws.spare = std::move(done); }

RangeImage build_range_image(std::span<const core::Point> points, const RangeImageConfig& config,
                             core::TimeNs t_ns) {
  RangeImageWorkspace workspace;
  return build_range_image(points, config, t_ns, workspace, RangeImageContent::pixels);
}

namespace {
double range2(const core::Point& p) {
  return static_cast<double>(p.x) * p.x + static_cast<double>(p.y) * p.y +
         static_cast<double>(p.z) * p.z;
}
}  // namespace

void project_points(std::span<const core::Point> points, const RangeImageConfig& config,
                    std::vector<int>& pixel) {
  const Grid grid(config);
  pixel.resize(points.size());
  const double max_r2 = config.max_range_m * config.max_range_m;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::Point& p = points[i];
    int u = 0, v = 0;
    if (!has_direction(p) || !grid.pixel(p.x, p.y, p.z, u, v)) {
      pixel[i] = -1;
      continue;
    }
    const int px = v * config.width + u;
    pixel[i] = range2(p) > max_r2 ? -2 - px : px;
  }
}

RangeImage build_range_image(std::span<const core::Point> points, const RangeImageConfig& config,
                             core::TimeNs t_ns, RangeImageWorkspace& ws,
                             RangeImageContent content) {
  project_points(points, config, ws.pixel);
  return build_range_image(points, ws.pixel, config, t_ns, ws, content);
}

RangeImage build_range_image(std::span<const core::Point> points, std::span<const int> pixel,
                             const RangeImageConfig& config, core::TimeNs t_ns,
                             RangeImageWorkspace& ws, RangeImageContent content) {
  if (pixel.size() != points.size())
    throw std::invalid_argument("range image: one projected pixel per point expected");
  RangeImage img;
  if (ws.spare) {
    img = std::move(*ws.spare);
    ws.spare.reset();
    img.points_.clear();
  }
  img.config_ = config;
  img.t_ns = t_ns;
  img.has_pixels_ = content == RangeImageContent::pixels;
  const Grid grid(config);
  const int w = config.width, h = config.height;
  const auto npix = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  using Cell = RangeImageWorkspace::Cell;
  std::vector<Cell>& cells = ws.cells;
  if (img.has_pixels_) cells.assign(npix, Cell{});

  // The points kept and their pixels; with the pixels, what the returns add up to per
  // pixel. The cells are spread over megabytes and the points jump between them, so each one is
  // fetched a few points ahead.
  if (img.points_.capacity() < points.size())  // headroom, as the images vary in size
    img.points_.reserve(points.size() + points.size() / 4);
  ws.pixel_of_point.clear();
  constexpr std::size_t kAhead = 8;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (img.has_pixels_ && i + kAhead < points.size()) {
      const int ahead = pixel[i + kAhead];
      if (ahead != -1)
        __builtin_prefetch(&cells[static_cast<std::size_t>(ahead >= 0 ? ahead : -2 - ahead)], 1);
    }
    const int code = pixel[i];
    if (code == -1) continue;
    if (code < -1) {  // a return beyond the range: background in this direction
      if (!img.has_pixels_) continue;
      Cell& cell = cells[static_cast<std::size_t>(-2 - code)];
      if (cell.count == 0) cell.nearest_m = -1.0F;
      continue;
    }
    const core::Point& p = points[i];
    ws.pixel_of_point.push_back(static_cast<std::uint32_t>(code));
    img.points_.push_back(p);
    if (!img.has_pixels_) continue;
    Cell& cell = cells[static_cast<std::size_t>(code)];
    const auto r = static_cast<float>(std::sqrt(range2(p)));
    if (cell.count == 0 || r < cell.nearest_m) cell.nearest_m = r;
    cell.reflectivity_sum += p.reflectivity;
    ++cell.count;
  }

  // The points by pixel, each pixel's in input order.
  stable_pixel_sort(ws.pixel_of_point, static_cast<std::uint32_t>(npix), img.order_,
                    img.pixel_of_entry_, ws.pixel_sort);
  if (!img.has_pixels_) return img;

  // (0,0,0) points: a fired direction without a return. Their direction is interpolated from the
  // nearest points with a direction before and after them on the same laser line.
  const auto stride = static_cast<std::size_t>(config.zero_neighbour_stride);
  const double min_cos = std::cos(config.max_interpolation_deg * kDeg);
  for (std::size_t lane = 0; lane < stride; ++lane) {
    std::size_t prev = points.size();  // none yet
    for (std::size_t i = lane; i < points.size(); i += stride) {
      if (!has_direction(points[i])) continue;
      if (prev != points.size() && i - prev > stride) {
        const core::Point& a = points[prev];
        const core::Point& b = points[i];
        const Eigen::Vector3d da = Eigen::Vector3d(a.x, a.y, a.z).normalized();
        const Eigen::Vector3d db = Eigen::Vector3d(b.x, b.y, b.z).normalized();
        if (da.dot(db) >= min_cos) {  // at most max_interpolation_deg apart
          const double steps = static_cast<double>((i - prev) / stride);
          for (std::size_t j = prev + stride; j < i; j += stride) {
            if (!is_zero(points[j])) continue;
            const double f = static_cast<double>((j - prev) / stride) / steps;
            const Eigen::Vector3d d = (1.0 - f) * da + f * db;
            int u = 0, v = 0;
            // Through float, as RangeImage::project takes it.
            if (!grid.pixel(static_cast<float>(d.x()), static_cast<float>(d.y()),
                            static_cast<float>(d.z()), u, v))
              continue;
            Cell& cell = cells[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(u)];
            if (cell.count == 0) cell.nearest_m = -1.0F;
          }
        }
      }
      prev = i;
    }
  }

  // Per pixel: class, nearest range, value wd * distance' + wi * intensity' (near and bright are
  // light), and the histogram of the lit values.
  img.classes_.create(h, w);
  img.range_.create(h, w);
  img.image_.create(h, w);
  ws.unscanned.create(h, w);
  const double wsum = config.distance_weight + config.intensity_weight;
  const double wd = config.distance_weight / wsum, wi = config.intensity_weight / wsum;
  const auto empty_value = static_cast<std::uint8_t>(config.no_return_value);
  std::array<int, 256> hist{};
  bool any_unscanned = false;
  for (int v = 0; v < h; ++v) {
    const Cell* row = cells.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(w);
    auto* cls = img.classes_.row(v);
    auto* rng = img.range_.row(v);
    auto* px = img.image_.row(v);
    auto* unscanned = ws.unscanned.row(v);
    for (int u = 0; u < w; ++u) {
      const Cell& c = row[u];
      unscanned[u] = 0;
      if (c.count > 0) {
        const double d = 1.0 - static_cast<double>(c.nearest_m) / config.max_range_m;
        const double in = static_cast<double>(c.reflectivity_sum) / (255.0 * c.count);
        const double value = 255.0 * std::clamp(wd * d + wi * in, 0.0, 1.0);
        px[u] = static_cast<std::uint8_t>(value + 0.5);  // rounded; value >= 0
        ++hist[px[u]];
        cls[u] = static_cast<std::uint8_t>(PixelClass::lit);
        rng[u] = c.nearest_m;
        continue;
      }
      px[u] = empty_value;
      rng[u] = 0.0F;
      if (c.nearest_m < 0.0F) {
        cls[u] = static_cast<std::uint8_t>(PixelClass::no_return);
      } else {
        cls[u] = static_cast<std::uint8_t>(PixelClass::unscanned);
        unscanned[u] = 255;
        any_unscanned = true;
      }
    }
  }

  if (config.equalize) {
    const std::array<std::uint8_t, 256> lut = equalisation_lut(hist);
    for (int v = 0; v < h; ++v) {
      const auto* cls = img.classes_.row(v);
      auto* px = img.image_.row(v);
      for (int u = 0; u < w; ++u)
        if (cls[u] == static_cast<std::uint8_t>(PixelClass::lit)) px[u] = lut[px[u]];
    }
  }

  // Unscanned pixels take the nearest scanned pixel's value: a lit neighbour's, or the sky's.
  if (any_unscanned) fill_nearest(img.image_, ws.unscanned, ws.fill);
  if (config.speck_max_area > 0) remove_specks(img.image_, img.classes_, config, ws);
  return img;
}

}  // namespace uavtrack::detect
