#pragma once
// A .lvx 1.1 file made byte by byte, with what each byte means. The layout is that of
// recording/include/uavtrack/recording/lvx_reader.hpp (livox_ros_driver's lvx_file.h).

#include <cstdint>
#include <cstring>
#include <vector>

namespace lvx_golden {
struct Bytes {
  std::vector<std::uint8_t> v;
  void u8(int x) { v.push_back(static_cast<std::uint8_t>(x)); }
  void u32(std::uint32_t x) {
    for (int i = 0; i < 4; ++i) u8(static_cast<int>((x >> (8 * i)) & 0xFF));
  }
  void u64(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) u8(static_cast<int>((x >> (8 * i)) & 0xFF));
  }
  void f32(float f) {
    std::uint32_t x;
    std::memcpy(&x, &f, 4);
    u32(x);
  }
  void text(const char* s, std::size_t width) {
    const std::size_t n = std::strlen(s);
    for (std::size_t i = 0; i < width; ++i) u8(i < n ? s[i] : 0);
  }
};

// One package of data type 2 (extended Cartesian): device index, then the 18-byte SDK header and
// 96 records of 14 bytes. Record 0 is a return at (1.000, -0.500, 0.250) m, reflectivity 100,
// tag 0x10; the other 95 are (0, 0, 0), no return.
inline void type2_package(Bytes& b, std::uint64_t time_ns) {
  b.u8(0);                                  // device index
  b.u8(5);                                  // packet version
  b.u8(1);                                  // slot
  b.u8(1);                                  // LiDAR id
  b.u8(0);                                  // reserved
  b.u32(0);                                 // status code
  b.u8(0);                                  // timestamp type 0: ns since power-on
  b.u8(2);                                  // data type 2
  b.u64(time_ns);                           // timestamp
  b.u32(1000);                              // x mm
  b.u32(static_cast<std::uint32_t>(-500));  // y mm
  b.u32(250);                               // z mm
  b.u8(100);                                // reflectivity
  b.u8(0x10);                               // tag
  for (int i = 1; i < 96; ++i)
    for (int k = 0; k < 14; ++k) b.u8(0);
}

// One IMU package (data type 6): 18-byte header, then gyro x y z and acc x y z (float32).
inline void imu_package(Bytes& b, std::uint64_t time_ns) {
  b.u8(0);
  b.u8(5);
  b.u8(1);
  b.u8(1);
  b.u8(0);
  b.u32(0);
  b.u8(0);
  b.u8(6);
  b.u64(time_ns);
  for (float f : {0.01F, 0.02F, 0.03F, 0.0F, 0.0F, 1.0F}) b.f32(f);
}

constexpr std::size_t kType2Package = 1 + 18 + 96 * 14;  // 1363
constexpr std::size_t kImuPackage = 1 + 18 + 24;         // 43

inline std::vector<std::uint8_t> golden_file() {
  Bytes b;
  // Public header (24 bytes): signature, version 1.1.0.0, magic 0xAC0EA767 little-endian.
  b.text("livox_tech", 16);
  for (int x : {1, 1, 0, 0}) b.u8(x);
  b.u32(0xAC0EA767);
  // Private header (5 bytes): 50 ms frames, one device.
  b.u32(50);
  b.u8(1);
  // Device info (59 bytes): codes, index 0, type 3 (Horizon), extrinsics enabled and given.
  b.text("0TFDG3B006H2Z11", 16);
  b.text("", 16);
  b.u8(0);
  b.u8(3);
  b.u8(1);
  for (float f : {1.5F, -2.0F, 90.0F, 0.1F, -0.2F, 1.25F}) b.f32(f);
  // Frame 0 at byte 88 (24 + 5 + 59): two type 2 packages.
  const std::uint64_t f0 = 88, f1 = f0 + 24 + 2 * kType2Package;
  b.u64(f0);
  b.u64(f1);
  b.u64(0);
  type2_package(b, 1'000'000);
  type2_package(b, 1'400'000);
  // Frame 1: an IMU package, then one more type 2 package.
  const std::uint64_t f2 = f1 + 24 + kImuPackage + kType2Package;
  b.u64(f1);
  b.u64(f2);
  b.u64(1);
  imu_package(b, 50'000'000);
  type2_package(b, 51'000'000);
  return b.v;
}

}  // namespace lvx_golden
