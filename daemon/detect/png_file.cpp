#include "png_file.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace uavtrack::detect_cli {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng's error callback must not return: it keeps the message and jumps back to write_png.
void on_png_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// The libpng calls, apart so that no C++ object with a destructor lives across setjmp.
bool write_rows(png_structp png, png_infop info, std::FILE* file, const detect::Picture& picture,
                png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(picture.width()),
               static_cast<png_uint_32>(picture.height()), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_bgr(png);  // a picture's rows are BGR
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

bool write_png(const std::string& path, const detect::Picture& picture, std::string& error) {
  if (picture.empty()) {
    error = path + ": expected a non-empty picture";
    return false;
  }
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    error = path + ": " + std::strerror(errno);
    return false;
  }
  std::string png_message;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &png_message, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    error = path + ": libpng could not start";
    return false;
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(picture.height()));
  for (int r = 0; r < picture.height(); ++r)
    rows[static_cast<std::size_t>(r)] =
        const_cast<png_bytep>(reinterpret_cast<const png_byte*>(picture.row(r)));
  bool ok = write_rows(png, info, file.get(), picture, rows.data());
  if (!ok) error = path + ": " + png_message;
  png_destroy_write_struct(&png, &info);
  if (ok && std::fflush(file.get()) != 0) {
    error = path + ": " + std::strerror(errno);
    ok = false;
  }
  return ok;
}

}  // namespace uavtrack::detect_cli
