#pragma once
// The tracker's state after a scan as the LCM message track_state_t.

#include <uavtrack/track_state_t.hpp>

#include "state_sink.hpp"
#include "uavtrack/core/track_state.hpp"

namespace uavtrack::lcm_io {

// track_state_t.STATUS_* of a track status.
std::int8_t to_lcm_status(core::TrackStatus status);

// Fills every field of out from s; allocates nothing.
void fill_state_message(const pipeline::PublishedState& s, uavtrack::track_state_t& out);
uavtrack::track_state_t make_state_message(const pipeline::PublishedState& s);

}  // namespace uavtrack::lcm_io
