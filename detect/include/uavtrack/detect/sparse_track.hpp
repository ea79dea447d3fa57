#pragma once
// A far UAV returns a point every few scans (Eq. 5: about 0.1 per scan at 34 m), too few for a
// cluster in any one range image. Over a second its returns still lie on one straight track: this
// finds the tracks of constant velocity that a handful of sparse points, each at its own time,
// agree on (a RANSAC over pairs of points, refined by least squares).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/detect/box_to_3d.hpp"

namespace uavtrack::detect {

struct SparseTrackConfig {
  double window_s = 1.0;        // points remembered this long (0: the search is off)
  int min_points = 8;           // on one track
  double tolerance_m = 0.3;     // a point's distance from the track at its time
  double min_span_s = 0.4;      // the track's points spread over at least this long
  double max_speed_mps = 15.0;  // faster tracks are chance alignments
  int max_points = 256;         // the newest points searched (bounds the search's cost)
};
core::ConfigErrors validate(const SparseTrackConfig& c);

struct TimedPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double t_s = 0.0;  // relative to the time the track is wanted at (usually <= 0)
};

struct SparseTrack {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // at t_s = 0
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  // of the points moved back along the track
  std::vector<std::uint32_t> members;                // indices into the points, by time
  double span_s = 0.0;                               // newest member's time minus oldest's
  double rms_m = 0.0;                                // of the members' distances from the track
};

// The tracks found, best (most points) first; disjoint: each point is on one track at most. A
// track has min_points points within tolerance_m over min_span_s, moves at most max_speed_mps,
// and its motion-compensated extent fits the UAV.
std::vector<SparseTrack> find_sparse_tracks(std::span<const TimedPoint> points,
                                            const SparseTrackConfig& config,
                                            const UavSizeConfig& size);

}  // namespace uavtrack::detect
