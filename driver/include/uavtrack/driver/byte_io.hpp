#pragma once
// Little-endian loads and stores of unaligned wire fields, plus bounds-checked cursors.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

namespace uavtrack::driver {

namespace detail {

template <class U>
constexpr U byteswap(U v) {
  U out = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    out = static_cast<U>((out << 8) | ((v >> (8 * i)) & 0xFF));
  }
  return out;
}

template <std::size_t N>
struct uint_of_size;
template <>
struct uint_of_size<1> {
  using type = std::uint8_t;
};
template <>
struct uint_of_size<2> {
  using type = std::uint16_t;
};
template <>
struct uint_of_size<4> {
  using type = std::uint32_t;
};
template <>
struct uint_of_size<8> {
  using type = std::uint64_t;
};

}  // namespace detail

// Reads a little-endian T (integer or IEEE-754 float) from p, which need not be aligned.
template <class T>
T load_le(const std::uint8_t* p) {
  static_assert(std::is_trivially_copyable_v<T>);
  using U = typename detail::uint_of_size<sizeof(T)>::type;
  U raw;
  std::memcpy(&raw, p, sizeof(U));
  if constexpr (std::endian::native == std::endian::big) raw = detail::byteswap(raw);
  return std::bit_cast<T>(raw);
}

// Writes v little-endian to p, which need not be aligned.
template <class T>
void store_le(std::uint8_t* p, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  using U = typename detail::uint_of_size<sizeof(T)>::type;
  U raw = std::bit_cast<U>(v);
  if constexpr (std::endian::native == std::endian::big) raw = detail::byteswap(raw);
  std::memcpy(p, &raw, sizeof(U));
}

// Sequential reader over a byte span. Reading past the end yields zeros and clears ok().
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <class T>
  T get() {
    if (bytes_.size() - pos_ < sizeof(T) || !ok_) {
      ok_ = false;
      return T{};
    }
    T v = load_le<T>(bytes_.data() + pos_);
    pos_ += sizeof(T);
    return v;
  }

  void get_bytes(std::span<std::uint8_t> out) {
    if (bytes_.size() - pos_ < out.size() || !ok_) {
      ok_ = false;
      return;
    }
    std::memcpy(out.data(), bytes_.data() + pos_, out.size());
    pos_ += out.size();
  }

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

// Sequential writer into a byte span. Writing past the end writes nothing and clears ok().
class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> bytes) : bytes_(bytes) {}

  template <class T>
  void put(T v) {
    if (bytes_.size() - pos_ < sizeof(T) || !ok_) {
      ok_ = false;
      return;
    }
    store_le<T>(bytes_.data() + pos_, v);
    pos_ += sizeof(T);
  }

  void put_bytes(std::span<const std::uint8_t> in) {
    if (bytes_.size() - pos_ < in.size() || !ok_) {
      ok_ = false;
      return;
    }
    if (!in.empty()) std::memcpy(bytes_.data() + pos_, in.data(), in.size());
    pos_ += in.size();
  }

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] std::size_t written() const { return pos_; }

 private:
  std::span<std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace uavtrack::driver
