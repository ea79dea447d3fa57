#pragma once
// The daemon's configuration: one YAML file (config/uavtrack.yaml documents every key), with
// command-line overrides (--set key=value) checked exactly like the file. An unknown key, a
// wrong type or an out-of-range value is an error naming the file, line, key and expected form.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/core/dual_tracker.hpp"
#include "uavtrack/core/scan_assembler.hpp"
#include "uavtrack/detect/builtin_detector.hpp"
#include "uavtrack/detect/range_image.hpp"
#include "uavtrack/detect/yolo_config.hpp"
#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::config {

struct DeviceSettings {
  std::string broadcast_code;  // "": the first device heard
  std::string device_ip;       // "": any address
  std::string host_ip;         // "": the local address towards the device
  std::string broadcast_bind = "0.0.0.0";
  std::uint16_t broadcast_port = driver::protocol::kHostBroadcastPort;
  std::string host_bind = "0.0.0.0";  // command and data sockets
  std::uint16_t cmd_port = driver::protocol::kHostCmdPort;
  std::uint16_t data_port = driver::protocol::kHostDataPort;  // point packets; IMU packets share it
  bool imu = true;                                            // ask the device for IMU packets
  int receive_buffer_bytes = 8 * 1024 * 1024;
  double heartbeat_timeout_s = 3.0;  // no heartbeat answer this long: device lost
  double data_timeout_s = 1.0;       // streaming and no data this long: device lost
};

enum class InitMode : std::uint8_t {
  command = 0,
  position = 1,
  detect = 2
};  // = track_command_t.INIT_*
const char* to_string(InitMode mode);

struct TrackSettings {
  InitMode init_mode = InitMode::detect;          // automatic unless a start position is configured
  std::optional<Eigen::Vector3d> start_position;  // init_mode position: where the track starts
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();
  double max_abs_position_m = 500.0;   // commands: bound of each position component
  double max_abs_velocity_mps = 50.0;  // commands: bound of each velocity component
  bool reacquire = true;               // init_mode detect: detect again after the track is lost
};

// Automatic initialisation (init_mode detect): range images of integrated scans and the
// built-in detector.
// Which detector finds the UAV: the built-in one, or YOLOv5 with the user's own ONNX model.
enum class DetectorKind : std::uint8_t { builtin, yolo };
const char* to_string(DetectorKind kind);

struct DetectSettings {
  int integrate_scans = 30;
  int every_scans = 10;
  int handoff_scans = 3;  // pipeline::DetectionStageConfig::handoff_scans
  detect::RangeImageConfig image;
  detect::BuiltinDetectorConfig builtin;
  DetectorKind detector = DetectorKind::builtin;
  detect::YoloConfig yolo;  // detector yolo; its boxes go through builtin's cluster and uav size
};

struct LcmSettings {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  std::string state_channel = "UAVTRACK_STATE";
  std::string status_channel = "UAVTRACK_STATUS";
  std::string command_channel = "UAVTRACK_CMD";
  double status_period_s = 1.0;
  // false: no command is listened to (on a vehicle where the configuration alone starts tracks;
  // LCM has no authentication).
  bool accept_commands = true;
};

struct DaemonConfig {
  DeviceSettings device;
  core::ScanAssemblerConfig scan;
  std::size_t ring_blocks = 4096;
  core::DualTrackerConfig tracker;  // window_policy.scan_period_s follows scan.period_s
  TrackSettings track;
  DetectSettings detect;
  LcmSettings lcm;
  std::string log_level = "info";
};

// Where a key's value came from: a file and line (1-based), or a command-line override.
struct Origin {
  std::string source;  // file path, or "--set KEY=VALUE"
  int line = 0;        // 0: no line (an override, or a default the file does not set)
  int column = 0;
};

struct ConfigIssue {
  Origin origin;
  std::string key;              // dotted, e.g. "tracker.ast.max_scans"
  std::string expected;         // e.g. "an integer in [1, 50]"
  std::string got;              // the offending text ("" when none, e.g. a missing key)
  std::string message() const;  // "FILE:LINE:COL: KEY: expected FORM, got VALUE"
};

struct LoadResult {
  DaemonConfig config;  // valid only when ok()
  std::vector<ConfigIssue> errors;
  bool ok() const { return errors.empty(); }
  std::string describe() const;  // the messages, one per line
};

// Reads and checks the file; then applies overrides ("key=value", the value in YAML: a number,
// a word, [x, y, z], ~) in order, with the same checks.
LoadResult load_config(const std::string& path, const std::vector<std::string>& overrides = {});
// The same checks on text (source names it in messages).
LoadResult parse_config(const std::string& yaml_text, const std::string& source,
                        const std::vector<std::string>& overrides = {});
// Applies overrides to an already checked configuration.
LoadResult apply_overrides(const DaemonConfig& base, const std::vector<std::string>& overrides);

// Checks of values against each other and against core's ranges; keys are dotted config keys.
core::ConfigErrors validate(const DaemonConfig& c);

// The configuration as YAML, every key present (the defaults, for DaemonConfig{}).
std::string to_yaml(const DaemonConfig& c);

// `uavtrack run --check-config`: loads and checks, prints "PATH: configuration OK" to stdout or
// the errors to stderr; returns 0 when valid, 1 when not.
int check_config(const std::string& path, const std::vector<std::string>& overrides = {});

// The tracker's and scan assembler's configuration for the pipeline.
core::DualTrackerConfig tracker_config(const DaemonConfig& c);

}  // namespace uavtrack::config
