#pragma once
// Livox Viewer's .lvx files, format 1.1 (the Horizon/Tele/Avia era; .lvx2 is SDK2's and another
// format), read over a byte stream. The layout followed is that of Livox's own reader, the packed
// structs of Livox-SDK/livox_ros_driver's lvx_file.h and lvx_file.cpp (LvxFilePublicHeader,
// LvxFilePrivateHeader, LvxFileDeviceInfo, FrameHeader, LvxFilePacket), all little-endian:
//   public header, 24 bytes: signature "livox_tech" padded with zeros to 16, version[4] (1.1.0.0),
//     magic u32 0xAC0EA767;
//   private header, 5 bytes: frame duration u32 (ms, 50), device count u8;
//   device info, 59 bytes each: lidar broadcast code [16], hub broadcast code [16], device index
//     u8, device type u8, extrinsic enable u8, roll, pitch, yaw (f32, degrees), x, y, z (f32, m);
//   frames: current offset u64, next offset u64, frame index u64, then packages up to next offset;
//   package: device index u8, then exactly an SDK data packet: version, slot, LiDAR id, reserved,
//     status code u32, timestamp type, data type, timestamp [8], and a full packet's points of that
//     data type (0-8: 100, 100, 96, 96, 48, 48, 1, 30, 30 records).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/recording/byte_stream.hpp"

namespace uavtrack::recording {

inline constexpr std::uint32_t kLvxMagic = 0xAC0EA767;
inline constexpr std::size_t kLvxPublicHeaderSize = 24;
inline constexpr std::size_t kLvxPrivateHeaderSize = 5;
inline constexpr std::size_t kLvxDeviceInfoSize = 59;
inline constexpr std::size_t kLvxFrameHeaderSize = 24;

struct LvxDevice {
  std::string lidar_code, hub_code;  // broadcast codes (zero padding removed)
  std::uint8_t index = 0;
  std::uint8_t type = 0;  // Livox device type (Horizon: 3? see device_type_name)
  bool extrinsic_enabled = false;
  float roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  float x_m = 0, y_m = 0, z_m = 0;
};
const char* device_type_name(std::uint8_t type);

struct LvxHeader {
  std::array<std::uint8_t, 4> version{};
  std::uint32_t frame_duration_ms = 0;
  std::vector<LvxDevice> devices;
};

struct LvxPackage {
  std::uint8_t device = 0;
  std::span<const std::uint8_t> packet;  // the SDK data packet, valid until the next call
  std::uint64_t frame_index = 0;
  std::uint64_t offset = 0;  // of the package in the file
};

struct LvxCounters {
  std::uint64_t frames = 0;
  std::uint64_t packages = 0;
  std::array<std::uint64_t, 9> by_data_type{};
};

class LvxReader {
 public:
  LvxReader(ByteStream& in, std::string name);
  // Reads the headers and the device table; false: error() says why.
  bool open();
  enum class Next { package, end, error };
  Next next(LvxPackage& p);

  const LvxHeader& header() const { return header_; }
  const LvxCounters& counters() const { return counters_; }
  const std::string& error() const { return error_; }
  double progress() const;

 private:
  bool fail(std::uint64_t offset, const std::string& what);
  bool read_frame();

  ByteStream& in_;
  std::string name_;
  LvxHeader header_;
  LvxCounters counters_;
  std::string error_;
  std::vector<std::uint8_t> frame_;  // the current frame's packages
  std::uint64_t frame_offset_ = 0;   // file offset of frame_[0]
  std::uint64_t frame_index_ = 0;
  std::size_t at_ = 0;
  std::string frame_error_;  // the current frame is cut short: reported after its packages
  bool done_ = false;
};

}  // namespace uavtrack::recording
