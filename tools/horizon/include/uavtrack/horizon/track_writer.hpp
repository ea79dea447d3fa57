#pragma once
// Writes one simulated track as DIR/NAME.pcap (data packets through driver/'s encoder, in
// Ethernet/IPv4/UDP frames), DIR/NAME.gt.tum (the UAV's pose at truth_rate_hz, sensor time,
// orientation = heading) and DIR/NAME.info.json (facts about the track). Same seed, same bytes.

#include <cstdint>
#include <string>

#include "uavtrack/horizon/suite.hpp"

namespace uavtrack::horizon {

struct TrackFiles {
  std::string pcap, truth, info;
};
TrackFiles track_files(const std::string& dir, const std::string& name);

struct TrackResult {
  bool ok = false;
  std::string error;
  std::uint64_t packets = 0;       // written
  std::uint64_t packets_lost = 0;  // left out (TrackSensor::packet_loss)
  std::uint64_t pcap_bytes = 0;
  std::uint64_t truth_lines = 0;
  VisibilityFacts facts;
  double simulate_s = 0.0;  // wall time of the whole track
};

// seed: the run's seed (the track's own is derived from it and the track's name).
TrackResult write_track(const SuiteSpec& suite, const TrackSpec& track, const std::string& dir,
                        std::uint64_t seed);

}  // namespace uavtrack::horizon
