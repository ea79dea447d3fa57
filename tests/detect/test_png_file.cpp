// The PNG writer of `uavtrack detect --save-images`, read back with libpng.

#include <png.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <vector>

#include "png_file.hpp"
#include "temp_dir.hpp"

namespace detect = uavtrack::detect;
using uavtrack::detect_cli::write_png;

namespace {

struct Decoded {
  png_uint_32 width = 0, height = 0;
  std::vector<png_byte> rgb;
};

Decoded read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Decoded d;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return d;
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) return d;
  d.width = image.width;
  d.height = image.height;
  return d;
}

}  // namespace

TEST_CASE("a BGR picture is written as an RGB PNG of the same size and pixels") {
  const TempDir dir("png-file");
  detect::Picture bgr(3, 5, detect::Bgr{10, 20, 30});
  bgr.at(2, 4) = detect::Bgr{255, 0, 7};
  const std::string path = dir.file("image.png");
  std::string error;
  REQUIRE(write_png(path, bgr, error));
  const Decoded d = read_png(path);
  REQUIRE(d.width == 5);
  REQUIRE(d.height == 3);
  CHECK(d.rgb[0] == 30);  // R of the first pixel: BGR turned to RGB
  CHECK(d.rgb[1] == 20);
  CHECK(d.rgb[2] == 10);
  const std::size_t last = (2 * 5 + 4) * 3;
  CHECK(d.rgb[last] == 7);
  CHECK(d.rgb[last + 1] == 0);
  CHECK(d.rgb[last + 2] == 255);
}

TEST_CASE("an empty picture or an unwritable path is refused with the reason") {
  const TempDir dir("png-file");
  std::string error;
  CHECK_FALSE(write_png(dir.file("empty.png"), detect::Picture(), error));
  CHECK(error.find("non-empty picture") != std::string::npos);
  CHECK_FALSE(write_png(dir.file("no/such/dir/x.png"), detect::Picture(2, 2), error));
  CHECK(error.find("No such file") != std::string::npos);
}
