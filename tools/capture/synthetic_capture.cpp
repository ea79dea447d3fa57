#include "synthetic_capture.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/pcap_writer.hpp"

namespace uavtrack::capture {

namespace {
synthetic::StreamConfig slotted(synthetic::StreamConfig c) {
  c.slotted = true;
  return c;
}
}  // namespace

SyntheticPacketStream::SyntheticPacketStream(synthetic::StreamConfig stream,
                                             synthetic::Trajectory trajectory,
                                             driver::DataType type)
    : stream_(slotted(std::move(stream)), std::move(trajectory)), type_(type), per_packet_(0) {
  const auto& layout = driver::layout_of(type);
  if (layout.format == driver::PointFormat::cartesian && layout.returns_per_record == 1 &&
      stream_.config().slots % static_cast<int>(layout.max_points()) == 0)
    per_packet_ = layout.max_points();
}

std::string SyntheticPacketStream::encode(std::span<const core::Point> chunk) {
  const auto header =
      driver::make_packet_header(type_, driver::TimestampType::none, chunk.front().t_ns);
  if (!header) return "packet header: " + std::string(driver::to_string(header.error()));
  const auto size = driver::encode_point_packet(buf_, *header, chunk);
  if (!size) return "packet: " + std::string(driver::to_string(size.error()));
  size_ = *size;
  return {};
}

SyntheticCaptureResult write_synthetic_capture(const SyntheticCaptureSpec& spec,
                                               const std::string& pcap_path,
                                               const std::string& truth_path) {
  SyntheticCaptureResult r;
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
  SyntheticPacketStream packets(spec.stream, spec.trajectory, spec.data_type);
  const synthetic::StreamConfig& sc = packets.stream().config();
  const int scans = static_cast<int>(std::lround(spec.seconds / sc.scan_period_s));
  for (int s = 0; s < scans && r.error.empty(); ++s) {
    r.error = packets.next_scan([&](std::span<const std::uint8_t> payload, core::TimeNs last_ns) {
      const driver::UdpDatagram d{spec.device_ip, spec.host_ip, spec.device_port, spec.data_port,
                                  payload};
      // Each datagram leaves the sensor 20 us after its last point.
      pcap.write(last_ns - sc.t0_ns + spec.capture_t0_ns + 20'000, d);
      ++r.packets;
    });
  }
  const double dt = 1.0 / spec.truth_rate_hz;
  const int n = static_cast<int>(std::floor(spec.seconds * spec.truth_rate_hz)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d p = spec.trajectory(t);
    const std::int64_t ns = sc.t0_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
    std::fprintf(truth, "%lld.%09lld %.6f %.6f %.6f 0 0 0 1\n",
                 static_cast<long long>(ns / 1'000'000'000),
                 static_cast<long long>(ns % 1'000'000'000), p.x(), p.y(), p.z());
    ++r.truth_lines;
  }
  std::fclose(truth);
  r.ok = r.error.empty();
  return r;
}

}  // namespace uavtrack::capture
