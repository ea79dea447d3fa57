#include "status_timeline.hpp"

#include <cstdio>

namespace uavtrack::pipeline {

void StatusTimeline::on_state(const PublishedState& p) {
  const core::TrackState& s = p.state;
  ++scans_;
  if (intervals_.empty() || intervals_.back().status != s.status) {
    intervals_.push_back({s.status, s.t_ns, s.t_ns, 0});
  }
  intervals_.back().to_ns = s.t_ns;
  ++intervals_.back().scans;
  if (keep_ && s.has_estimate) estimates_.push_back({s.t_ns, s.position});
}

std::uint64_t StatusTimeline::scans_with(core::TrackStatus status) const {
  std::uint64_t n = 0;
  for (const auto& i : intervals_) n += i.status == status ? i.scans : 0;
  return n;
}

std::string StatusTimeline::describe() const {
  std::string out;
  if (intervals_.empty()) return "no scans";
  const core::TimeNs t0 = intervals_.front().from_ns;
  char buf[160];
  for (std::size_t i = 0; i < intervals_.size(); ++i) {
    const auto& v = intervals_[i];
    if (i == 12 && intervals_.size() > 14) {
      std::snprintf(buf, sizeof buf, "; ... %zu more changes", intervals_.size() - 13);
      out += buf;
      i = intervals_.size() - 2;
      continue;
    }
    std::snprintf(buf, sizeof buf, "%s%.2f-%.2f s %s (%llu scans)", out.empty() ? "" : "; ",
                  core::to_seconds(v.from_ns - t0), core::to_seconds(v.to_ns - t0),
                  core::to_string(v.status), static_cast<unsigned long long>(v.scans));
    out += buf;
  }
  return out;
}

}  // namespace uavtrack::pipeline
