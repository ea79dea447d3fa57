#include "capture_scans.hpp"

#include "recorded_points.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::pipeline {

std::string for_each_scan(const std::string& capture, const core::ScanAssemblerConfig& scan,
                          const std::function<void(const core::ScanView&)>& on_scan,
                          const std::string& topic) {
  recording::RecordingOptions options;
  options.topic = topic;
  recording::OpenedRecording opened = recording::open_recording(capture, options);
  if (!opened.source) return opened.error;
  pipeline::RecordedPoints points(*opened.source);
  core::ScanAssembler assembler(scan);
  std::span<const core::Point> batch;
  while (points.next(batch)) assembler.add(batch, on_scan);
  assembler.flush(on_scan);
  return opened.source->error();
}

}  // namespace uavtrack::pipeline
