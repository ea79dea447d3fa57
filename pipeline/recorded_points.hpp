#pragma once
// The points of a recording of any kind, in recording order, for offline tools that assemble
// scans themselves: SDK packets decoded as the pipeline decodes datagrams, a bag's points as they
// come.

#include <span>

#include "datagram_decoder.hpp"
#include "point_block.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::pipeline {

class RecordedPoints {
 public:
  explicit RecordedPoints(recording::RecordedSource& source) : source_(source) {}
  // The next packet's or message's points (packets that are not point packets are skipped);
  // false at the end or at damage (the source's error() says where).
  bool next(std::span<const core::Point>& points);
  const DecoderCounters& decoder() const { return decoder_.counters(); }

 private:
  recording::RecordedSource& source_;
  DatagramDecoder decoder_;
  PointBlock block_;
  recording::RecordedItem item_;
};

}  // namespace uavtrack::pipeline
