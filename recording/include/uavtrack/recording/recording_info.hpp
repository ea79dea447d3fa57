#pragma once
// `uavtrack info FILE`: what a recording holds, for any kind: its kind, length, the streams or
// topics in it with their packet or message counts, and the sensor's timestamp type.

#include <string>

#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::recording {

struct RecordingInfo {
  std::string text;   // the report, one fact per line
  std::string error;  // damage met while reading (the report covers what came before it)
  bool cannot_open = false;
};

RecordingInfo describe_recording(const std::string& path, const RecordingOptions& options = {});

}  // namespace uavtrack::recording
