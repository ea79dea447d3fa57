#pragma once
// Which initialisation started the current track; values of track_command_t.INIT_* (and of
// config::InitMode), -1 when no track has been started.

#include <cstdint>

namespace uavtrack::pipeline {

enum class TrackOrigin : std::int8_t { none = -1, command = 0, position = 1, detect = 2 };

inline const char* to_string(TrackOrigin o) {
  switch (o) {
    case TrackOrigin::command:
      return "command";
    case TrackOrigin::position:
      return "position";
    case TrackOrigin::detect:
      return "detect";
    case TrackOrigin::none:
      break;
  }
  return "none";
}

}  // namespace uavtrack::pipeline
