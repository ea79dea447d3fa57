#pragma once
// The captures an evaluation runs over, each with its ground truth and the known start of its
// track: the truth at the first scan on which the UAV is visible (info.json first_visible_s),
// else at the capture's first scan time.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "eval_truth.hpp"
#include "uavtrack/core/rigid_fit.hpp"
#include "uavtrack/core/scan_assembler.hpp"
#include "uavtrack/core/trajectory_error.hpp"
#include "uavtrack/driver/capture_source.hpp"

namespace uavtrack::eval {

struct EvalCapture {
  std::string name;     // file name without .pcap
  std::string pcap;     // the recording: pcap/pcapng, ROS 1 bag or .lvx
  std::string truth;    // TUM
  std::string info{};   // NAME.info.json of the simulator, or empty
  std::string topic{};  // a bag's LiDAR topic (empty: its only one)
  // Motion capture in the bag instead of the TUM truth: this topic, in a world frame.
  std::string truth_topic{};
  std::optional<core::RigidTransform> truth_transform{};  // world to sensor, when known
  std::optional<core::TimeNs> time_offset_ns{};           // sensor - truth clock; else estimated
  std::optional<Eigen::Vector3d> init{};  // the start when the truth cannot give it (sensor frame)
};

struct CaptureList {
  std::vector<EvalCapture> captures;  // sorted by name
  std::string error;
};

// Every DIR/NAME.pcap with its DIR/NAME.gt.tum (a capture without truth is an error naming it).
CaptureList find_suite(const std::string& dir);

struct KnownStart {
  core::TimeNs first_scan_ns = 0;  // stamp of the first scan the tracker sees
  // From info.json: the sensor time the replay starts from (the start of the scan period in
  // which the UAV is first visible), and that time in seconds from the track start.
  std::optional<core::TimeNs> start_ns;
  std::optional<double> first_visible_s;   // of start_ns (known_start_s when the suite gives it)
  std::optional<core::TimeNs> visible_ns;  // where the UAV is first visible (first_visible_s)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // central difference of the truth, 0.1 s
  std::vector<core::TimedPosition> truth;  // sensor frame and clock (world truth: as far as known)
  // Truth in a world frame (bag topic, or TUM with a transform): as recorded, on its own clock.
  bool world_truth = false;
  std::vector<core::TimedPosition> truth_world;
  OffsetGuess offset;
  // World truth without a transform and no init given: the track starts by detection.
  bool detect_start = false;
  std::string error;
  bool no_truth = false;  // the truth file has no pose (a capture without a UAV): nothing to score
};

// first_visible_s (or known_start_s, which a suite may set for a UAV too far to be "visible" at
// its start) and sensor_t0_ns of a simulator's info.json; error names the file and key.
struct VisibleStart {
  std::optional<double> first_visible_s;  // null in the file: never visible
  std::optional<double> known_start_s;
  std::optional<core::TimeNs> sensor_t0_ns;
  std::string error;
};
VisibleStart read_visible_start(const std::string& info_json);

// Reads the truth and the capture's first point packet (or the info.json's first visible time). The
// first scan is stamped at the end of the scan period holding the first point, as the scan
// assembler stamps it.
KnownStart known_start(const EvalCapture& c, const core::ScanAssemblerConfig& scan,
                       const driver::CaptureFilter& filter = {});

// Mean rate of change of the truth's horizontal heading (rad/s) over the time it moves faster
// than min_speed_mps, sampled every step_s; 0 for a track that never moves.
double mean_turn_rate(const std::vector<core::TimedPosition>& truth, double step_s = 0.1,
                      double min_speed_mps = 0.5);

}  // namespace uavtrack::eval
