#include "live_ingest.hpp"

#include <algorithm>
#include <chrono>

namespace uavtrack::live {

std::int64_t realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {
std::uint32_t host_order(const driver::Ipv4& ip) {
  return std::uint32_t{ip[0]} << 24 | std::uint32_t{ip[1]} << 16 | std::uint32_t{ip[2]} << 8 |
         ip[3];
}
}  // namespace

LiveIngest::LiveIngest(driver::DeviceSessionConfig config, pipeline::TrackingPipeline* pipeline,
                       driver::RotatingPcapWriter* recorder,
                       std::function<void(const driver::SessionEvent&)> on_event)
    : pipeline_(pipeline), recorder_(recorder) {
  if (const auto ip = driver::parse_ipv4(config.host_bind)) host_ip_ = host_order(*ip);
  driver::DeviceSessionCallbacks callbacks;
  callbacks.on_event = std::move(on_event);
  callbacks.on_datagram = [this](std::span<const std::uint8_t> payload,
                                 const driver::Endpoint& from, std::int64_t received_ns) {
    on_datagram(payload, from, received_ns);
  };
  // With a pipeline, reads pause until shortly before the datagram that closes a scan is due.
  if (pipeline_) {
    pacer_.emplace(pipeline_->scan_period_ns());
    callbacks.quiet_for = [this] { return pacer_->quiet(realtime_ns()); };
  }
  session_ = std::make_unique<driver::DeviceSession>(std::move(config), std::move(callbacks));
}

LiveIngest::~LiveIngest() { stop(); }

void LiveIngest::start() { session_->start(); }

void LiveIngest::stop() {
  if (session_) session_->stop();
  if (recorder_) recorder_->flush();
}

void LiveIngest::on_datagram(std::span<const std::uint8_t> payload, const driver::Endpoint& from,
                             std::int64_t received_ns) {
  datagrams_.fetch_add(1, std::memory_order_relaxed);
  // The kernel's receipt time, on the host's monotonic clock for the latency of states.
  const std::int64_t now = realtime_ns();
  const std::int64_t received = received_ns > 0 ? received_ns : now;
  if (pipeline_) {
    pipeline_->push_datagram(payload,
                             pipeline::monotonic_ns() - std::max<std::int64_t>(0, now - received));
    pacer_->observe(received, pipeline_->newest_pushed_t_ns());
  }
  if (recorder_) {
    const driver::UdpDatagram d{host_order(from.ip), host_ip_, from.port, session_->data_port(),
                                payload};
    if (!recorder_->write(received, d)) record_failures_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace uavtrack::live
