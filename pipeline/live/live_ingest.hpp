#pragma once
// The ingest side of the live daemon: the device session's data datagrams, as they came, into the
// tracking pipeline (the same decoder as replay) and, when recording, into a pcap file, each with
// the time the kernel received it. With a pipeline, reads are paced by a ReadPacer.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "read_pacer.hpp"
#include "tracking_pipeline.hpp"
#include "uavtrack/driver/device_session.hpp"
#include "uavtrack/driver/rotating_pcap_writer.hpp"

namespace uavtrack::live {

class LiveIngest {
 public:
  // pipeline and recorder may be null; both must outlive this object.
  LiveIngest(driver::DeviceSessionConfig config, pipeline::TrackingPipeline* pipeline,
             driver::RotatingPcapWriter* recorder,
             std::function<void(const driver::SessionEvent&)> on_event = {});
  ~LiveIngest();

  void start();
  void stop();
  driver::SessionSnapshot snapshot() const { return session_->snapshot(); }
  std::uint16_t data_port() const { return session_->data_port(); }
  std::uint16_t broadcast_port() const { return session_->broadcast_port(); }
  std::uint64_t datagrams() const { return datagrams_.load(); }
  std::uint64_t record_failures() const { return record_failures_.load(); }

 private:
  void on_datagram(std::span<const std::uint8_t> payload, const driver::Endpoint& from,
                   std::int64_t received_ns);

  pipeline::TrackingPipeline* pipeline_;
  driver::RotatingPcapWriter* recorder_;
  std::uint32_t host_ip_ = 0;
  std::atomic<std::uint64_t> datagrams_{0};
  std::atomic<std::uint64_t> record_failures_{0};
  std::optional<ReadPacer> pacer_;  // with a pipeline; the session's data thread only
  std::unique_ptr<driver::DeviceSession> session_;
};

std::int64_t realtime_ns();

}  // namespace uavtrack::live
