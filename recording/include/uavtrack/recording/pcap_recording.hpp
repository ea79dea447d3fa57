#pragma once
// A pcap/pcapng capture as a recorded source: the UDP datagrams to the data port.

#include "uavtrack/driver/capture_source.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::recording {

class PcapRecording final : public RecordedSource {
 public:
  PcapRecording(const std::string& path, const driver::CaptureFilter& filter, RecordingKind kind);
  bool ok() const { return source_.ok(); }

  RecordingKind kind() const override { return kind_; }
  bool next(RecordedItem& item) override;
  const std::string& error() const override { return source_.error(); }
  double progress() const override { return source_.progress(); }
  std::string describe() const override;
  const driver::CaptureCounters* capture_counters() const override { return &source_.counters(); }

 private:
  driver::CaptureSource source_;
  driver::CaptureFilter filter_;
  RecordingKind kind_;
  driver::CapturedDatagram d_;
};

}  // namespace uavtrack::recording
