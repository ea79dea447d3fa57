#include "synthetic_capture.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/pcap_writer.hpp"

namespace uavtrack::capture {

SyntheticCaptureResult write_synthetic_capture(const SyntheticCaptureSpec& spec,
                                               const std::string& pcap_path,
                                               const std::string& truth_path) {
  SyntheticCaptureResult r;
  synthetic::StreamConfig sc = spec.stream;
  sc.slotted = true;
  const auto& layout = driver::layout_of(spec.data_type);
  const int per_packet = static_cast<int>(layout.max_points());
  if (layout.format != driver::PointFormat::cartesian || layout.returns_per_record != 1 ||
      sc.slots % per_packet != 0) {
    r.error = "synthetic captures are single-return Cartesian (data types 0 and 2)";
    return r;
  }
  driver::PcapWriter pcap(pcap_path);
  if (!pcap.ok()) {
    r.error = pcap.error();
    return r;
  }
  std::FILE* truth = std::fopen(truth_path.c_str(), "w");
  if (truth == nullptr) {
    r.error = truth_path + ": cannot write";
    return r;
  }
  synthetic::SyntheticStream stream(sc, spec.trajectory);
  std::array<std::uint8_t, driver::kMaxDataPacketSize> buf{};
  const int scans = static_cast<int>(std::lround(spec.seconds / sc.scan_period_s));
  for (int s = 0; s < scans && r.error.empty(); ++s) {
    const auto points = stream.next_scan();
    for (std::size_t i = 0; i + static_cast<std::size_t>(per_packet) <= points.size();
         i += static_cast<std::size_t>(per_packet)) {
      const auto chunk = points.subspan(i, static_cast<std::size_t>(per_packet));
      const auto header = driver::make_packet_header(spec.data_type, driver::TimestampType::none,
                                                     chunk.front().t_ns);
      if (!header) {
        r.error = "packet header: " + std::string(driver::to_string(header.error()));
        break;
      }
      const auto size = driver::encode_point_packet(buf, *header, chunk);
      if (!size) {
        r.error = "packet: " + std::string(driver::to_string(size.error()));
        break;
      }
      driver::UdpDatagram d{spec.device_ip, spec.host_ip, spec.device_port, spec.data_port,
                            std::span<const std::uint8_t>(buf.data(), *size)};
      // Each datagram leaves the sensor right after its last point.
      const std::int64_t sent = chunk.back().t_ns - sc.t0_ns + spec.capture_t0_ns + 20'000;
      pcap.write(sent, d);
      ++r.packets;
    }
  }
  const double dt = 1.0 / spec.truth_rate_hz;
  const int n = static_cast<int>(std::floor(spec.seconds * spec.truth_rate_hz)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d p = spec.trajectory(t);
    const std::int64_t ns = sc.t0_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
    std::fprintf(truth, "%lld.%09lld %.6f %.6f %.6f 0 0 0 1\n",
                 static_cast<long long>(ns / 1'000'000'000), static_cast<long long>(ns % 1'000'000'000),
                 p.x(), p.y(), p.z());
    ++r.truth_lines;
  }
  std::fclose(truth);
  r.ok = r.error.empty();
  return r;
}

}  // namespace uavtrack::capture
