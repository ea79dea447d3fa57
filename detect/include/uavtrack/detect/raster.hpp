#pragma once
// A row-major image of one value per pixel, with its own buffer: what the range image and its
// scratch planes are made of.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

namespace uavtrack::detect {

// Leaves a default-constructed pixel uninitialised: a plane is written whole after each create,
// so zeroing it first would cost a pass over megabytes per range image.
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  explicit UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
class Raster {
 public:
  Raster() = default;
  Raster(int height, int width, T value = T{}) { assign(height, width, value); }

  // Sized to height x width; the pixels' values are unspecified until written. Reuses the
  // buffer when it is large enough, so that a scratch plane allocates once.
  void create(int height, int width) {
    if (height < 0 || width < 0) throw std::invalid_argument("raster: negative size");
    height_ = height;
    width_ = width;
    pixels_.resize(static_cast<std::size_t>(height) * static_cast<std::size_t>(width));
  }
  void assign(int height, int width, T value) {
    create(height, width);
    fill(value);
  }
  void fill(T value) { std::fill(pixels_.begin(), pixels_.end(), value); }

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  bool same_size(const Raster<auto>& other) const {
    return width_ == other.width() && height_ == other.height();
  }

  T* row(int v) { return pixels_.data() + offset(v, 0); }
  const T* row(int v) const { return pixels_.data() + offset(v, 0); }
  T& at(int v, int u) { return pixels_[offset(v, u)]; }
  const T& at(int v, int u) const { return pixels_[offset(v, u)]; }
  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  std::size_t size() const { return pixels_.size(); }

  friend bool operator==(const Raster& a, const Raster& b) {
    return a.same_size(b) && std::equal(a.pixels_.begin(), a.pixels_.end(), b.pixels_.begin());
  }

 private:
  std::size_t offset(int v, int u) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(u);
  }

  int height_ = 0;
  int width_ = 0;
  std::vector<T, UninitialisedAllocator<T>> pixels_;
};

}  // namespace uavtrack::detect
