#include "uavtrack/recording/lvx_reader.hpp"

#include <algorithm>

#include "uavtrack/driver/byte_io.hpp"
#include "uavtrack/driver/packet_layout.hpp"

namespace uavtrack::recording {

using driver::load_le;

const char* device_type_name(std::uint8_t type) {
  // Livox SDK 1 DeviceType.
  switch (type) {
    case 0:
      return "Hub";
    case 1:
      return "Mid-40";
    case 2:
      return "Tele-15";
    case 3:
      return "Horizon";
    case 6:
      return "Mid-70";
    case 7:
      return "Avia";
    default:
      return "unknown device type";
  }
}

namespace {
// A frame of a 50 ms frame duration holds a few hundred packages; this bound catches nonsense.
constexpr std::uint64_t kMaxFrameBytes = 64u << 20;

std::string code_of(const std::uint8_t* p) {
  std::string s(reinterpret_cast<const char*>(p), 16);
  s.resize(std::min(s.find('\0'), s.size()));
  return s;
}
}  // namespace

LvxReader::LvxReader(ByteStream& in, std::string name) : in_(in), name_(std::move(name)) {}

bool LvxReader::fail(std::uint64_t offset, const std::string& what) {
  error_ = name_ + ": byte " + std::to_string(offset) + ": " + what;
  done_ = true;
  return false;
}

double LvxReader::progress() const {
  return in_.size() > 0 ? static_cast<double>(in_.offset()) / static_cast<double>(in_.size()) : 0.0;
}

bool LvxReader::open() {
  std::array<std::uint8_t, kLvxPublicHeaderSize + kLvxPrivateHeaderSize> h{};
  if (!in_.read_exact(h)) return fail(0, "shorter than the .lvx headers (29 bytes)");
  if (std::string_view(reinterpret_cast<const char*>(h.data()), 16) !=
      std::string_view("livox_tech\0\0\0\0\0\0", 16))
    return fail(0, "not a .lvx file (no 'livox_tech' signature)");
  std::copy_n(h.begin() + 16, 4, header_.version.begin());
  const auto& v = header_.version;
  const std::string version = std::to_string(v[0]) + "." + std::to_string(v[1]) + "." +
                              std::to_string(v[2]) + "." + std::to_string(v[3]);
  if (v[0] != 1 || v[1] != 1)
    return fail(16, "format version " + version + " (this reader knows 1.1, Livox Viewer 1 for " +
                        "Horizon, Tele and Avia; 1.0 files of the Mid-40/100 era lay out frames " +
                        "differently)");
  const std::uint32_t magic = load_le<std::uint32_t>(h.data() + 20);
  if (magic != kLvxMagic)
    return fail(
        20, "magic code 0x" + [&] {
          char b[9];
          std::snprintf(b, sizeof b, "%08X", magic);
          return std::string(b);
        }() + " (expected 0xAC0EA767)");
  header_.frame_duration_ms = load_le<std::uint32_t>(h.data() + 24);
  const std::uint8_t count = h[28];
  if (count == 0) return fail(28, "the device table is empty (device count 0)");
  std::array<std::uint8_t, kLvxDeviceInfoSize> d{};
  for (std::uint8_t i = 0; i < count; ++i) {
    const std::uint64_t at = in_.offset();
    if (!in_.read_exact(d))
      return fail(at, "the file ends inside device info " + std::to_string(i) + " of " +
                          std::to_string(count));
    LvxDevice dev;
    dev.lidar_code = code_of(d.data());
    dev.hub_code = code_of(d.data() + 16);
    dev.index = d[32];
    dev.type = d[33];
    dev.extrinsic_enabled = d[34] != 0;
    dev.roll_deg = load_le<float>(d.data() + 35);
    dev.pitch_deg = load_le<float>(d.data() + 39);
    dev.yaw_deg = load_le<float>(d.data() + 43);
    dev.x_m = load_le<float>(d.data() + 47);
    dev.y_m = load_le<float>(d.data() + 51);
    dev.z_m = load_le<float>(d.data() + 55);
    header_.devices.push_back(dev);
  }
  return true;
}

bool LvxReader::read_frame() {
  const std::uint64_t at = in_.offset();
  std::array<std::uint8_t, kLvxFrameHeaderSize> h{};
  const std::size_t got = in_.read(h);
  if (got == 0) {
    done_ = true;
    return false;
  }
  if (got < h.size())
    return fail(at, "the file ends inside the header of frame " + std::to_string(frame_index_));
  const std::uint64_t current = load_le<std::uint64_t>(h.data());
  const std::uint64_t next = load_le<std::uint64_t>(h.data() + 8);
  const std::uint64_t index = load_le<std::uint64_t>(h.data() + 16);
  if (current != at)
    return fail(at, "frame header says it starts at byte " + std::to_string(current));
  if (next < current + kLvxFrameHeaderSize || next - current > kMaxFrameBytes)
    return fail(at, "frame " + std::to_string(index) + " says the next frame is at byte " +
                        std::to_string(next));
  frame_index_ = index;
  const std::uint64_t body = next - current - kLvxFrameHeaderSize;
  frame_.resize(static_cast<std::size_t>(body));
  frame_.resize(in_.read(frame_));
  frame_offset_ = at + kLvxFrameHeaderSize;
  at_ = 0;
  frame_error_.clear();
  if (frame_.size() < body)
    frame_error_ = "frame " + std::to_string(index) + " is cut short: the file ends after " +
                   std::to_string(frame_.size()) + " of its " + std::to_string(body) + " bytes";
  ++counters_.frames;
  return true;
}

LvxReader::Next LvxReader::next(LvxPackage& p) {
  while (!done_) {
    if (at_ >= frame_.size()) {
      if (!frame_error_.empty()) {
        fail(frame_offset_ + at_, frame_error_);
        return Next::error;
      }
      if (!read_frame()) break;
      continue;
    }
    const std::uint64_t where = frame_offset_ + at_;
    const std::size_t left = frame_.size() - at_;
    if (left < 11) {
      // A cut frame's packages are used up to the last whole one, then the damage is reported.
      fail(where, !frame_error_.empty() ? frame_error_
                                        : "a package header runs past the end of frame " +
                                              std::to_string(frame_index_));
      return Next::error;
    }
    const std::uint8_t type = frame_[at_ + 10];
    const auto* layout = driver::find_layout(type);
    if (layout == nullptr) {
      fail(where, "a package of data type " + std::to_string(type) + " (known: 0-8)");
      return Next::error;
    }
    const std::size_t size = 1 + layout->full_packet_size();
    if (left < size) {
      if (!frame_error_.empty()) {
        fail(where, frame_error_);
        return Next::error;
      }
      fail(where, "a package of data type " + std::to_string(type) + " (" + std::to_string(size) +
                      " bytes) runs past the end of frame " + std::to_string(frame_index_));
      return Next::error;
    }
    p.device = frame_[at_];
    p.packet = std::span<const std::uint8_t>(frame_.data() + at_ + 1, size - 1);
    p.frame_index = frame_index_;
    p.offset = where;
    at_ += size;
    ++counters_.packages;
    ++counters_.by_data_type[type];
    return Next::package;
  }
  done_ = true;
  return error_.empty() ? Next::end : Next::error;
}

}  // namespace uavtrack::recording
