#include "daemon_config.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "lcm_url.hpp"
#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::config {

const char* to_string(InitMode mode) {
  switch (mode) {
    case InitMode::command:
      return "command";
    case InitMode::position:
      return "position";
    case InitMode::detect:
      return "detect";
  }
  return "unknown";
}

const char* to_string(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::builtin:
      return "builtin";
    case DetectorKind::yolo:
      return "yolo";
  }
  return "unknown";
}

std::string ConfigIssue::message() const {
  std::string out = origin.source;
  if (origin.line > 0) {
    out += ':' + std::to_string(origin.line);
    if (origin.column > 0) out += ':' + std::to_string(origin.column);
  }
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += "expected " + expected;
  if (!got.empty()) out += ", got " + got;
  return out;
}

std::string LoadResult::describe() const {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.message();
  }
  return out;
}

namespace {

using YAML::Node;

// What yaml-cpp's exception says, in words: its recursion guard says only "bad file".
std::string yaml_problem(const YAML::Exception& e) {
  if (dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr)
    return "nesting too deep for the YAML parser (no key here is more than 4 levels deep)";
  return e.msg;
}

// ---------------------------------------------------------------------------------------------
// Reading scalars of one form; false when the node is not of that form.

// A number, finite: YAML's .nan and .inf are read as numbers, and no key takes them.
bool read_double(const Node& n, double& out) {
  return n.IsScalar() && YAML::convert<double>::decode(n, out) && std::isfinite(out);
}

bool non_finite(const Node& n) {
  double v = 0.0;
  return n.IsScalar() && YAML::convert<double>::decode(n, v) && !std::isfinite(v);
}

bool read_int(const Node& n, long long& out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stoll(s, &used, 10);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

bool read_bool(const Node& n, bool& out) {
  return n.IsScalar() && YAML::convert<bool>::decode(n, out);
}

bool read_vec3(const Node& n, Eigen::Vector3d& out) {
  if (!n.IsSequence() || n.size() != 3) return false;
  for (std::size_t i = 0; i < 3; ++i) {
    double v = 0.0;
    if (!read_double(n[i], v)) return false;
    out[static_cast<Eigen::Index>(i)] = v;
  }
  return true;
}

std::string shown(const Node& n) {
  constexpr const char* kNonFinite = " (not a finite number)";
  if (!n.IsDefined() || n.IsNull()) return "nothing (null)";
  if (n.IsScalar()) return "'" + n.Scalar() + "'" + (non_finite(n) ? kNonFinite : "");
  if (n.IsSequence()) {
    std::string out = "a list of " + std::to_string(n.size());
    for (const auto& item : n) {
      if (non_finite(item)) return out + " with '" + item.Scalar() + "'" + kNonFinite;
    }
    return out;
  }
  return "a mapping";
}

Node vec3_node(const Eigen::Vector3d& v) {
  Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(v[i]);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// ---------------------------------------------------------------------------------------------
// The schema: every key, its expected form, how to read and write it.

struct Field {
  std::string key;
  std::string expected;
  std::function<bool(const Node&, DaemonConfig&)> read;
  std::function<Node(const DaemonConfig&)> write;
};

template <class Get>
Field number(std::string key, Get get) {
  return {std::move(key), "a number",
          [get](const Node& n, DaemonConfig& c) {
            double v = 0.0;
            if (!read_double(n, v)) return false;
            get(c) = v;
            return true;
          },
          [get](const DaemonConfig& c) { return Node(get(c)); }};
}

template <class Get>
Field integer(std::string key, Get get, long long lo, long long hi) {
  std::string expected = "an integer";
  if (lo > std::numeric_limits<int>::min() || hi < std::numeric_limits<int>::max()) {
    expected += " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  return {std::move(key), expected,
          [get, lo, hi](const Node& n, DaemonConfig& c) {
            long long v = 0;
            if (!read_int(n, v) || v < lo || v > hi) return false;
            using T = std::remove_reference_t<decltype(get(c))>;
            get(c) = static_cast<T>(v);
            return true;
          },
          [get](const DaemonConfig& c) { return Node(static_cast<long long>(get(c))); }};
}

template <class Get>
Field boolean(std::string key, Get get) {
  return {std::move(key), "true or false",
          [get](const Node& n, DaemonConfig& c) {
            bool v = false;
            if (!read_bool(n, v)) return false;
            get(c) = v;
            return true;
          },
          [get](const DaemonConfig& c) { return Node(get(c)); }};
}

// A string; null_is_empty: null reads as ""; ok: the form check.
template <class Get>
Field text(std::string key, Get get, std::string expected, bool null_is_empty = false,
           std::function<bool(const std::string&)> ok = {}) {
  return {std::move(key), std::move(expected),
          [get, null_is_empty, ok](const Node& n, DaemonConfig& c) {
            std::string v;
            if (n.IsNull() && null_is_empty) {
              v.clear();
            } else if (n.IsScalar()) {
              v = n.Scalar();
            } else {
              return false;
            }
            if (ok && !ok(v)) return false;
            get(c) = v;
            return true;
          },
          [get](const DaemonConfig& c) { return Node(get(c)); }};
}

Field address(std::string key, std::string DeviceSettings::*member, bool empty_ok) {
  std::string expected = "an IPv4 address such as 192.168.1.50";
  if (empty_ok) expected += ", or \"\" (any)";
  return text(
      std::move(key), [member](auto& c) -> auto& { return c.device.*member; }, expected, empty_ok,
      [empty_ok](const std::string& s) {
        return (empty_ok && s.empty()) || driver::parse_ipv4(s).has_value();
      });
}

template <class E, class Get>
Field choice(std::string key, Get get, std::vector<std::pair<std::string, E>> names) {
  std::string expected = "one of ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) expected += ", ";
    expected += names[i].first;
  }
  return {std::move(key), expected,
          [get, names](const Node& n, DaemonConfig& c) {
            if (!n.IsScalar()) return false;
            for (const auto& [name, value] : names) {
              if (n.Scalar() == name) {
                get(c) = value;
                return true;
              }
            }
            return false;
          },
          [get, names](const DaemonConfig& c) {
            for (const auto& [name, value] : names) {
              if (get(c) == value) return Node(name);
            }
            return Node();
          }};
}

template <class Get>
Field vec3(std::string key, Get get, std::string unit) {
  return {std::move(key), "a list of three numbers [x, y, z] (" + unit + ")",
          [get](const Node& n, DaemonConfig& c) {
            Eigen::Vector3d v;
            if (!read_vec3(n, v)) return false;
            get(c) = v;
            return true;
          },
          [get](const DaemonConfig& c) { return vec3_node(get(c)); }};
}

template <class Get>
Field optional_vec3(std::string key, Get get, std::string unit) {
  return {std::move(key), "a list of three numbers [x, y, z] (" + unit + "), or ~ (none)",
          [get](const Node& n, DaemonConfig& c) {
            if (n.IsNull()) {
              get(c).reset();
              return true;
            }
            Eigen::Vector3d v;
            if (!read_vec3(n, v)) return false;
            get(c) = v;
            return true;
          },
          [get](const DaemonConfig& c) {
            return get(c) ? vec3_node(*get(c)) : Node(YAML::NodeType::Null);
          }};
}

template <class Get>
Field optional_number(std::string key, Get get, std::string unset) {
  return {
      std::move(key), "a number, or ~ (" + unset + ")",
      [get](const Node& n, DaemonConfig& c) {
        if (n.IsNull()) {
          get(c).reset();
          return true;
        }
        double v = 0.0;
        if (!read_double(n, v)) return false;
        get(c) = v;
        return true;
      },
      [get](const DaemonConfig& c) { return get(c) ? Node(*get(c)) : Node(YAML::NodeType::Null); }};
}

constexpr const char* kLcmUrlForm = "an LCM URL such as udpm://239.255.76.67:7667?ttl=0";

#define UT_FIELD(path) \
  [](auto& c) -> auto& { return c.path; }

constexpr long long kIntMin = std::numeric_limits<int>::min();
constexpr long long kIntMax = std::numeric_limits<int>::max();

// The keys of device: the LiDAR session.
void add_device_fields(std::vector<Field>& f) {
  const auto code_ok = [](const std::string& s) {
    return s.size() <= 15 && std::all_of(s.begin(), s.end(), [](char ch) {
             return std::isalnum(static_cast<unsigned char>(ch)) != 0;
           });
  };
  f.push_back(text("device.broadcast_code", UT_FIELD(device.broadcast_code),
                   "the device's broadcast code (up to 15 letters and digits), or \"\" (the "
                   "first device heard)",
                   true, code_ok));
  f.push_back(address("device.device_ip", &DeviceSettings::device_ip, true));
  f.push_back(address("device.host_ip", &DeviceSettings::host_ip, true));
  f.push_back(address("device.broadcast_bind", &DeviceSettings::broadcast_bind, false));
  f.push_back(integer("device.broadcast_port", UT_FIELD(device.broadcast_port), 0, 65535));
  f.push_back(address("device.host_bind", &DeviceSettings::host_bind, false));
  f.push_back(integer("device.cmd_port", UT_FIELD(device.cmd_port), 0, 65535));
  f.push_back(integer("device.data_port", UT_FIELD(device.data_port), 0, 65535));
  f.push_back(boolean("device.imu", UT_FIELD(device.imu)));
  f.push_back(integer("device.receive_buffer_bytes", UT_FIELD(device.receive_buffer_bytes), kIntMin,
                      kIntMax));
  f.push_back(number("device.heartbeat_timeout_s", UT_FIELD(device.heartbeat_timeout_s)));
  f.push_back(number("device.data_timeout_s", UT_FIELD(device.data_timeout_s)));
}

// The keys of scan and pipeline: scan assembly and the ring.
void add_scan_fields(std::vector<Field>& f) {
  f.push_back(
      {"scan.period_s", "a number",
       [](const Node& n, DaemonConfig& c) {
         double v = 0.0;
         if (!read_double(n, v)) return false;
         // Out-of-range values are kept recognisable for validate().
         c.scan.period_ns = std::isfinite(v) && std::abs(v) < 1e6
                                ? static_cast<core::TimeNs>(std::llround(v * 1e9))
                                : -1;
         return true;
       },
       [](const DaemonConfig& c) { return Node(static_cast<double>(c.scan.period_ns) * 1e-9); }});
  f.push_back(integer("scan.max_gap_scans", UT_FIELD(scan.max_gap_scans), kIntMin, kIntMax));
  f.push_back(integer("pipeline.ring_blocks", UT_FIELD(ring_blocks), 0, kIntMax));
}

// The keys of tracker: the dual tracker.
void add_tracker_fields(std::vector<Field>& f) {
  using core::Decay;
  using core::Estimators;
  using core::Feedback;
  using core::FusionMethod;
  using core::MotionModel;
  using core::NoiseModel;
  f.push_back(choice<MotionModel>("tracker.model", UT_FIELD(tracker.model),
                                  {{"imm", MotionModel::imm},
                                   {"ekf_ctrv", MotionModel::ekf_ctrv},
                                   {"kf_cv", MotionModel::kf_cv}}));
  f.push_back(choice<Estimators>("tracker.estimators", UT_FIELD(tracker.estimators),
                                 {{"both", Estimators::both},
                                  {"ast_only", Estimators::ast_only},
                                  {"adt_only", Estimators::adt_only}}));
  f.push_back(choice<FusionMethod>("tracker.fusion", UT_FIELD(tracker.fusion),
                                   {{"ici", FusionMethod::ici},
                                    {"mean", FusionMethod::mean},
                                    {"weighted", FusionMethod::weighted}}));
  f.push_back(choice<Feedback>("tracker.feedback", UT_FIELD(tracker.feedback),
                               {{"reseed_unmeasured", Feedback::reseed_unmeasured},
                                {"overwrite", Feedback::overwrite},
                                {"none", Feedback::none}}));
  f.push_back(integer("tracker.ast.min_scans", UT_FIELD(tracker.ast.min_scans), kIntMin, kIntMax));
  f.push_back(integer("tracker.ast.max_scans", UT_FIELD(tracker.ast.max_scans), kIntMin, kIntMax));
  f.push_back(integer("tracker.adt.min_scans", UT_FIELD(tracker.adt.min_scans), kIntMin, kIntMax));
  f.push_back(integer("tracker.adt.max_scans", UT_FIELD(tracker.adt.max_scans), kIntMin, kIntMax));
  f.push_back(
      integer("tracker.window_capacity", UT_FIELD(tracker.window_capacity), kIntMin, kIntMax));
  f.push_back(number("tracker.search_radius_m", UT_FIELD(tracker.search_radius_m)));
  f.push_back(number("tracker.search_sigma", UT_FIELD(tracker.search_sigma)));
  f.push_back(number("tracker.max_search_radius_m", UT_FIELD(tracker.max_search_radius_m)));
  f.push_back(
      boolean("tracker.motion_compensated_search", UT_FIELD(tracker.motion_compensated_search)));
  f.push_back(boolean("tracker.lag_compensation", UT_FIELD(tracker.lag_compensation)));
  f.push_back(integer("tracker.min_points", UT_FIELD(tracker.min_points), kIntMin, kIntMax));
  f.push_back(number("tracker.gate_probability", UT_FIELD(tracker.gate_probability)));
  f.push_back(number("tracker.lost_after_s", UT_FIELD(tracker.lost_after_s)));
  f.push_back(choice<core::Lifecycle>(
      "tracker.lifecycle", UT_FIELD(tracker.lifecycle),
      {{"expected_points", core::Lifecycle::expected_points}, {"fixed", core::Lifecycle::fixed}}));
  f.push_back(number("tracker.lost_after_points", UT_FIELD(tracker.lost_after_points)));
  f.push_back(number("tracker.max_lost_after_s", UT_FIELD(tracker.max_lost_after_s)));
  f.push_back(choice<core::Association>("tracker.association", UT_FIELD(tracker.association),
                                        {{"uav_mode", core::Association::uav_mode},
                                         {"sphere_mean", core::Association::sphere_mean}}));
  f.push_back(number("tracker.mode_margin_m", UT_FIELD(tracker.mode_margin_m)));
  f.push_back(boolean("tracker.static_mask", UT_FIELD(tracker.static_mask)));
  f.push_back(number("tracker.ground_margin_m", UT_FIELD(tracker.ground_margin_m)));
  f.push_back(number("tracker.exclusion_radius_m", UT_FIELD(tracker.exclusion_radius_m)));
  f.push_back(number("tracker.background_end_s", UT_FIELD(tracker.background_end_s)));
  f.push_back(number("tracker.background_share", UT_FIELD(tracker.background_share)));
  f.push_back(optional_number("tracker.body_offset_m", UT_FIELD(tracker.body_offset_m),
                              "body_offset_fraction of window_policy.uav_size_m"));
  f.push_back(number("tracker.body_offset_fraction", UT_FIELD(tracker.body_offset_fraction)));
  f.push_back(number("tracker.body_offset_vertical_m", UT_FIELD(tracker.body_offset_vertical_m)));
  f.push_back(number("tracker.imm.straight_s", UT_FIELD(tracker.imm.straight_s)));
  f.push_back(number("tracker.imm.turning_s", UT_FIELD(tracker.imm.turning_s)));
  f.push_back(number("tracker.imm.manoeuvring_s", UT_FIELD(tracker.imm.manoeuvring_s)));
  f.push_back(number("tracker.imm.manoeuvre_accel", UT_FIELD(tracker.imm.manoeuvre_accel)));
  f.push_back(number("tracker.imm.straight_turn_sigma", UT_FIELD(tracker.imm.straight_turn_sigma)));
  f.push_back(number("tracker.scene.voxel_m", UT_FIELD(tracker.scene.voxel_m)));
  f.push_back(number("tracker.scene.bin_s", UT_FIELD(tracker.scene.bin_s)));
  f.push_back(number("tracker.scene.memory_s", UT_FIELD(tracker.scene.memory_s)));
  f.push_back(number("tracker.scene.static_fraction", UT_FIELD(tracker.scene.static_fraction)));
  f.push_back(number("tracker.scene.ready_s", UT_FIELD(tracker.scene.ready_s)));
  f.push_back(number("tracker.scene.ground_cell_m", UT_FIELD(tracker.scene.ground_cell_m)));
  f.push_back(number("tracker.scene.ground_search_m", UT_FIELD(tracker.scene.ground_search_m)));
  f.push_back(number("tracker.cell_size_m", UT_FIELD(tracker.cell_size_m)));
  f.push_back(
      integer("tracker.bootstrap_scans", UT_FIELD(tracker.bootstrap_scans), kIntMin, kIntMax));
  f.push_back(number("tracker.index_radius_m", UT_FIELD(tracker.index_radius_m)));
  f.push_back(choice<Decay>(
      "tracker.weighting.decay", UT_FIELD(tracker.weighting.decay),
      {{"exponential", Decay::exponential}, {"linear", Decay::linear}, {"none", Decay::none}}));
  f.push_back(number("tracker.weighting.gamma_per_s", UT_FIELD(tracker.weighting.gamma_per_s)));
  f.push_back(choice<NoiseModel>("tracker.noise.model", UT_FIELD(tracker.noise.model),
                                 {{"spread", NoiseModel::spread}, {"fixed", NoiseModel::fixed}}));
  f.push_back(number("tracker.noise.fixed_sigma_m", UT_FIELD(tracker.noise.fixed_sigma_m)));
  f.push_back(number("tracker.noise.floor_sigma_m", UT_FIELD(tracker.noise.floor_sigma_m)));
  f.push_back(number("tracker.noise.point_sigma_m", UT_FIELD(tracker.noise.point_sigma_m)));
  f.push_back(number("tracker.noise.prior_points", UT_FIELD(tracker.noise.prior_points)));
  f.push_back(number("tracker.process_noise.accel", UT_FIELD(tracker.process.accel)));
  f.push_back(number("tracker.process_noise.yaw_accel", UT_FIELD(tracker.process.yaw_accel)));
  f.push_back(
      number("tracker.process_noise.vertical_accel", UT_FIELD(tracker.process.vertical_accel)));
  f.push_back(number("tracker.initial.position_m", UT_FIELD(tracker.initial.position_m)));
  f.push_back(number("tracker.initial.velocity_mps", UT_FIELD(tracker.initial.velocity_mps)));
  f.push_back(number("tracker.initial.yaw_rad", UT_FIELD(tracker.initial.yaw_rad)));
  f.push_back(number("tracker.initial.yaw_rate_radps", UT_FIELD(tracker.initial.yaw_rate_radps)));
  f.push_back(
      number("tracker.window_policy.points_at_4m", UT_FIELD(tracker.window_policy.points_at_4m)));
  f.push_back(
      number("tracker.window_policy.min_points", UT_FIELD(tracker.window_policy.min_points)));
  f.push_back(
      number("tracker.window_policy.uav_size_m", UT_FIELD(tracker.window_policy.uav_size_m)));
  f.push_back(number("tracker.window_policy.max_blur_fraction",
                     UT_FIELD(tracker.window_policy.max_blur_fraction)));
  f.push_back(
      boolean("tracker.window_policy.speed_term", UT_FIELD(tracker.window_policy.speed_term)));
  f.push_back(boolean("tracker.window_policy.hold_min_points",
                      UT_FIELD(tracker.window_policy.hold_min_points)));
}

// The keys of track: how tracks start.
void add_track_fields(std::vector<Field>& f) {
  f.push_back(choice<InitMode>("track.init_mode", UT_FIELD(track.init_mode),
                               {{"command", InitMode::command},
                                {"position", InitMode::position},
                                {"detect", InitMode::detect}}));
  f.push_back(optional_vec3("track.start_position", UT_FIELD(track.start_position), "m"));
  f.push_back(vec3("track.start_velocity", UT_FIELD(track.start_velocity), "m/s"));
  f.push_back(number("track.max_abs_position_m", UT_FIELD(track.max_abs_position_m)));
  f.push_back(number("track.max_abs_velocity_mps", UT_FIELD(track.max_abs_velocity_mps)));
  f.push_back(boolean("track.reacquire", UT_FIELD(track.reacquire)));
}

// The keys of detect: automatic initialisation.
void add_detect_fields(std::vector<Field>& f) {
  f.push_back(integer("detect.integrate_scans", UT_FIELD(detect.integrate_scans), 1, 1000));
  f.push_back(integer("detect.every_scans", UT_FIELD(detect.every_scans), 1, 1000));
  f.push_back(integer("detect.handoff_scans", UT_FIELD(detect.handoff_scans), 0, 999));
  f.push_back(integer("detect.image.width", UT_FIELD(detect.image.width), 8, 8192));
  f.push_back(integer("detect.image.height", UT_FIELD(detect.image.height), 8, 8192));
  f.push_back(number("detect.image.fov_h_deg", UT_FIELD(detect.image.fov_h_deg)));
  f.push_back(number("detect.image.fov_v_deg", UT_FIELD(detect.image.fov_v_deg)));
  f.push_back(number("detect.image.max_range_m", UT_FIELD(detect.image.max_range_m)));
  f.push_back(number("detect.image.distance_weight", UT_FIELD(detect.image.distance_weight)));
  f.push_back(number("detect.image.intensity_weight", UT_FIELD(detect.image.intensity_weight)));
  f.push_back(integer("detect.image.zero_neighbour_stride",
                      UT_FIELD(detect.image.zero_neighbour_stride), 1, 64));
  f.push_back(number("detect.cluster.tolerance_m", UT_FIELD(detect.builtin.cluster.tolerance_m)));
  f.push_back(integer("detect.cluster.min_points", UT_FIELD(detect.builtin.cluster.min_points), 1,
                      1000000));
  f.push_back(number("detect.uav.min_size_m", UT_FIELD(detect.builtin.uav.min_size_m)));
  f.push_back(number("detect.uav.max_size_m", UT_FIELD(detect.builtin.uav.max_size_m)));
  f.push_back(number("detect.uav.max_height_m", UT_FIELD(detect.builtin.uav.max_height_m)));
  f.push_back(number("detect.uav.min_clearance_m", UT_FIELD(detect.builtin.min_clearance_m)));
  f.push_back(
      number("detect.builtin.background_after_s", UT_FIELD(detect.builtin.background_after_s)));
  f.push_back(boolean("detect.builtin.subtract_static", UT_FIELD(detect.builtin.subtract_static)));
  f.push_back(
      integer("detect.builtin.confirm_images", UT_FIELD(detect.builtin.confirm_images), 1, 100));
  f.push_back(
      number("detect.builtin.max_group_height_m", UT_FIELD(detect.builtin.max_group_height_m)));
  f.push_back(
      number("detect.builtin.streak_tolerance_m", UT_FIELD(detect.builtin.streak_tolerance_m)));
  f.push_back(
      number("detect.builtin.streak_min_speed_mps", UT_FIELD(detect.builtin.streak_min_speed_mps)));
  f.push_back(number("detect.builtin.sparse.window_s", UT_FIELD(detect.builtin.sparse.window_s)));
  f.push_back(integer("detect.builtin.sparse.min_points",
                      UT_FIELD(detect.builtin.sparse.min_points), 3, 10000));
  f.push_back(
      number("detect.builtin.sparse.tolerance_m", UT_FIELD(detect.builtin.sparse.tolerance_m)));
  f.push_back(
      number("detect.builtin.sparse.min_span_s", UT_FIELD(detect.builtin.sparse.min_span_s)));
  f.push_back(
      number("detect.builtin.sparse.max_speed_mps", UT_FIELD(detect.builtin.sparse.max_speed_mps)));
  f.push_back(integer("detect.builtin.sparse.max_points",
                      UT_FIELD(detect.builtin.sparse.max_points), 3, 100000));
  f.push_back(
      choice<DetectorKind>("detect.detector", UT_FIELD(detect.detector),
                           {{"builtin", DetectorKind::builtin}, {"yolo", DetectorKind::yolo}}));
  f.push_back(text("detect.yolo.model_path", UT_FIELD(detect.yolo.model_path),
                   "the path of a YOLOv5 ONNX model file, or \"\" (none)", true));
  f.push_back(integer("detect.yolo.input_width", UT_FIELD(detect.yolo.input_width), 32, 4096));
  f.push_back(integer("detect.yolo.input_height", UT_FIELD(detect.yolo.input_height), 32, 4096));
  f.push_back(integer("detect.yolo.channels", UT_FIELD(detect.yolo.channels), 1, 3));
  f.push_back(integer("detect.yolo.class_id", UT_FIELD(detect.yolo.class_id), 0, 9999));
  f.push_back(number("detect.yolo.confidence", UT_FIELD(detect.yolo.confidence)));
  f.push_back(number("detect.yolo.iou", UT_FIELD(detect.yolo.iou)));
}

// The keys of lcm: messages and commands.
void add_lcm_fields(std::vector<Field>& f) {
  const auto channel_ok = [](const std::string& s) {
    return !s.empty() && s.size() <= 63 && std::all_of(s.begin(), s.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '-' ||
             ch == '.' || ch == '/';
    });
  };
  const std::string channel_form = "a channel name (1 to 63 of A-Z a-z 0-9 _ - . /)";
  // The URL's form is checked in validate() by parse_lcm_url, which says what is wrong.
  f.push_back(text("lcm.url", UT_FIELD(lcm.url), kLcmUrlForm));
  f.push_back(boolean("lcm.accept_commands", UT_FIELD(lcm.accept_commands)));
  f.push_back(
      text("lcm.state_channel", UT_FIELD(lcm.state_channel), channel_form, false, channel_ok));
  f.push_back(
      text("lcm.status_channel", UT_FIELD(lcm.status_channel), channel_form, false, channel_ok));
  f.push_back(
      text("lcm.command_channel", UT_FIELD(lcm.command_channel), channel_form, false, channel_ok));
  f.push_back(number("lcm.status_period_s", UT_FIELD(lcm.status_period_s)));
}

// The keys of log.
void add_log_fields(std::vector<Field>& f) {
  f.push_back(choice<std::string>("log.level", UT_FIELD(log_level),
                                  {{"trace", "trace"},
                                   {"debug", "debug"},
                                   {"info", "info"},
                                   {"warn", "warn"},
                                   {"error", "error"},
                                   {"critical", "critical"},
                                   {"off", "off"}}));
}

std::vector<Field> make_schema() {
  std::vector<Field> f;
  add_device_fields(f);
  add_scan_fields(f);
  add_tracker_fields(f);
  add_track_fields(f);
  add_detect_fields(f);
  add_lcm_fields(f);
  add_log_fields(f);
  return f;
}

#undef UT_FIELD

const std::vector<Field>& schema() {
  static const std::vector<Field> s = make_schema();
  return s;
}

const Field* find_field(const std::string& key) {
  for (const auto& f : schema()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

bool is_section(const std::string& key) {
  for (const auto& f : schema()) {
    if (f.key.size() > key.size() && f.key.compare(0, key.size(), key) == 0 &&
        f.key[key.size()] == '.')
      return true;
  }
  return false;
}

// The keys directly under a section ("" the top level).
std::string children_of(const std::string& section) {
  std::set<std::string> names;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const auto& f : schema()) {
    if (f.key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = f.key.substr(prefix.size());
    names.insert(rest.substr(0, rest.find('.')));
  }
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reading a document.

struct Reader {
  DaemonConfig config;
  std::map<std::string, Origin> origins;
  std::vector<ConfigIssue> errors;

  Origin origin_of(const std::string& source, const Node& n, bool from_file) const {
    Origin o{source, 0, 0};
    if (from_file) {
      const YAML::Mark m = n.Mark();
      if (m.line >= 0) {
        o.line = m.line + 1;
        o.column = m.column + 1;
      }
    }
    return o;
  }

  void error(Origin o, std::string key, std::string expected, std::string got) {
    errors.push_back({std::move(o), std::move(key), std::move(expected), std::move(got)});
  }

  // One key with its value node; `key_node` locates unknown keys.
  void read_entry(const std::string& key, const Node& key_node, const Node& value,
                  const std::string& source, bool from_file) {
    if (const Field* f = find_field(key)) {
      const Origin o = origin_of(source, value.IsNull() ? key_node : value, from_file);
      origins[key] = o;
      if (!f->read(value, config)) error(o, key, f->expected, shown(value));
      return;
    }
    if (is_section(key)) {
      origins[key] = origin_of(source, key_node, from_file);
      if (value.IsNull()) return;  // an empty section keeps its defaults
      if (!value.IsMap()) {
        error(origin_of(source, value, from_file), key, "a mapping of " + children_of(key),
              shown(value));
        return;
      }
      read_map(value, key, source, from_file);
      return;
    }
    // The deepest section the key names, and the first part of the key below it that is unknown.
    std::string parent = key;
    do {
      const std::size_t dot = parent.rfind('.');
      parent = dot == std::string::npos ? "" : parent.substr(0, dot);
    } while (!parent.empty() && !is_section(parent));
    std::string unknown = key.substr(parent.empty() ? 0 : parent.size() + 1);
    unknown = unknown.substr(0, unknown.find('.'));
    error(origin_of(source, key_node, from_file), key,
          "a known key (" + (parent.empty() ? "sections: " : parent + ": ") + children_of(parent) +
              ")",
          "unknown key '" + unknown + "'");
  }

  void read_map(const Node& map, const std::string& prefix, const std::string& source,
                bool from_file) {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const Node& k = kv.first;
      if (!k.IsScalar()) {
        error(origin_of(source, k, from_file), prefix, "keys that are plain words", shown(k));
        continue;
      }
      const std::string key = prefix.empty() ? k.Scalar() : prefix + "." + k.Scalar();
      if (!seen.insert(k.Scalar()).second) {
        error(origin_of(source, k, from_file), key, "each key once",
              "a second '" + k.Scalar() + "'");
        continue;
      }
      read_entry(key, k, kv.second, source, from_file);
    }
  }

  void read_document(const Node& root, const std::string& source) {
    if (!root.IsDefined() || root.IsNull()) return;  // an empty file: every default
    if (!root.IsMap()) {
      error(origin_of(source, root, true), "", "a mapping of sections (" + children_of("") + ")",
            shown(root));
      return;
    }
    read_map(root, "", source, true);
  }

  void apply_override(const std::string& text) {
    const std::string source = "--set " + text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      error({source, 0, 0}, "", "KEY=VALUE, e.g. tracker.model=kf_cv", "'" + text + "'");
      return;
    }
    const std::string key = text.substr(0, eq);
    Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      error({source, 0, 0}, key, "a YAML value (a number, a word, [x, y, z] or ~)",
            yaml_problem(e));
      return;
    }
    read_entry(key, Node(key), value, source, false);
    origins[key] = {source, 0, 0};
  }

  // Errors of validate() placed where their keys came from.
  void check(const std::string& fallback_source) {
    for (const auto& e : validate(config)) {
      Origin o{fallback_source, 0, 0};
      // The key itself, else the closest section the document names.
      for (std::string k = e.parameter; !k.empty();) {
        if (const auto it = origins.find(k); it != origins.end()) {
          o = it->second;
          break;
        }
        const std::size_t dot = k.rfind('.');
        k = dot == std::string::npos ? "" : k.substr(0, dot);
      }
      std::string expected = e.allowed;
      const bool range = !expected.empty() && expected.front() == '[';
      if (range) {
        const bool integral = expected.find("(integer)") != std::string::npos;
        if (integral) expected = expected.substr(0, expected.find(" (integer)"));
        expected = (integral ? "an integer in " : "a number in ") + expected;
      }
      error(o, e.parameter, expected, e.value);
    }
  }
};

LoadResult finish(Reader& r, const std::string& source) {
  if (r.errors.empty()) r.check(source);
  std::stable_sort(r.errors.begin(), r.errors.end(),
                   [](const ConfigIssue& a, const ConfigIssue& b) {
                     if (a.origin.source != b.origin.source) return false;
                     return a.origin.line < b.origin.line;
                   });
  LoadResult out;
  out.errors = std::move(r.errors);
  if (out.errors.empty()) out.config = std::move(r.config);
  return out;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_text(core::ConfigErrors& e, const std::string& key, const std::string& value,
                const std::string& allowed, bool ok) {
  if (!ok) e.push_back({key, allowed, value});
}

}  // namespace

core::DualTrackerConfig tracker_config(const DaemonConfig& c) {
  core::DualTrackerConfig t = c.tracker;
  t.window_policy.scan_period_s = static_cast<double>(c.scan.period_ns) * 1e-9;
  return t;
}

core::ConfigErrors validate(const DaemonConfig& c) {
  core::ConfigErrors e;
  const auto& d = c.device;
  core::check_range(e, "device.receive_buffer_bytes", d.receive_buffer_bytes, 65536, 1 << 30);
  core::check_range(e, "device.heartbeat_timeout_s", d.heartbeat_timeout_s, 1.0, 600.0);
  core::check_range(e, "device.data_timeout_s", d.data_timeout_s, 0.05, 600.0);
  if (d.cmd_port != 0 && d.cmd_port == d.data_port) {
    e.push_back({"device.data_port", "a port other than device.cmd_port (or 0)",
                 std::to_string(d.data_port)});
  }

  const double period_s = static_cast<double>(c.scan.period_ns) * 1e-9;
  core::check_range(e, "scan.period_s", c.scan.period_ns > 0 ? period_s : -1.0, 1e-4, 1.0);
  for (auto& err : core::validate(c.scan)) {
    if (err.parameter == "scan.period_ns") continue;  // checked in seconds above
    e.push_back(err);
  }
  if (c.ring_blocks < 16 || c.ring_blocks > (1u << 20)) {
    e.push_back({"pipeline.ring_blocks", "[16, 1048576] (integer)", std::to_string(c.ring_blocks)});
  }

  for (auto err : core::validate(tracker_config(c))) {
    if (err.parameter == "window_policy.scan_period_s") continue;  // follows scan.period_s
    err.parameter = "tracker." + err.parameter;
    e.push_back(err);
  }

  const auto& t = c.track;
  core::check_range(e, "track.max_abs_position_m", t.max_abs_position_m, 1.0, 10000.0);
  core::check_range(e, "track.max_abs_velocity_mps", t.max_abs_velocity_mps, 0.1, 1000.0);
  for (auto err : detect::validate(c.detect.image)) {
    err.parameter = "detect.image." + err.parameter;
    e.push_back(err);
  }
  for (auto err : detect::validate(c.detect.builtin)) {
    // Keys: detect.cluster.*, detect.uav.* (with min_clearance_m), detect.builtin.* (the rest).
    const std::string& p = err.parameter;
    if (p.rfind("cluster.", 0) == 0 || p.rfind("uav.", 0) == 0) {
      err.parameter = "detect." + p;
    } else if (p == "min_clearance_m") {
      err.parameter = "detect.uav." + p;
    } else {
      err.parameter = "detect.builtin." + p;
    }
    e.push_back(err);
  }
  const bool yolo = c.detect.detector == DetectorKind::yolo;
  for (auto err : detect::validate(c.detect.yolo)) {
    if (err.parameter == "model_path" && !yolo) continue;  // a model only when it is used
    err.parameter = "detect.yolo." + err.parameter;
    e.push_back(err);
  }
  if (yolo && !c.detect.yolo.model_path.empty()) {
    // Checked here so that --check-config and the start say it; whether it is a YOLOv5 model is
    // checked when the detector loads it.
    const std::string& path = c.detect.yolo.model_path;
    std::ifstream model(path, std::ios::binary);
    const int err = errno;
    std::error_code ec;
    std::string why;
    if (!model) {
      why = std::strerror(err);
    } else if (!std::filesystem::is_regular_file(path, ec)) {
      why = "not a regular file";
    }
    if (!why.empty()) {
      e.push_back({"detect.yolo.model_path", "a readable ONNX model file (detect.detector is yolo)",
                   "'" + path + "' (" + why + ")"});
    }
  }
  if (t.init_mode == InitMode::position && !t.start_position) {
    e.push_back({"track.start_position", "[x, y, z] (m) when track.init_mode is position", "~"});
  }
  const auto check_vec = [&](const std::string& key, const Eigen::Vector3d& v, double limit) {
    const bool ok = v.allFinite() && v.cwiseAbs().maxCoeff() <= limit;
    if (!ok) {
      e.push_back({key, "[-" + fmt(limit) + ", " + fmt(limit) + "] for each of x, y, z",
                   "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]"});
    }
  };
  if (t.start_position) check_vec("track.start_position", *t.start_position, t.max_abs_position_m);
  check_vec("track.start_velocity", t.start_velocity, t.max_abs_velocity_mps);

  const auto& l = c.lcm;
  if (const LcmUrlParse url = parse_lcm_url(l.url); !url.url)
    e.push_back({"lcm.url", kLcmUrlForm, "'" + l.url + "' (" + url.error + ")"});
  core::check_range(e, "lcm.status_period_s", l.status_period_s, 0.1, 60.0);
  check_text(e, "lcm.status_channel", l.status_channel, "a channel other than lcm.state_channel",
             l.status_channel != l.state_channel);
  check_text(e, "lcm.command_channel", l.command_channel,
             "a channel other than lcm.state_channel and lcm.status_channel",
             l.command_channel != l.state_channel && l.command_channel != l.status_channel);
  return e;
}

LoadResult parse_config(const std::string& yaml_text, const std::string& source,
                        const std::vector<std::string>& overrides) {
  Reader r;
  try {
    r.read_document(YAML::Load(yaml_text), source);
  } catch (const YAML::Exception& ex) {
    const int line = ex.mark.line >= 0 ? ex.mark.line + 1 : 0;
    const int col = ex.mark.column >= 0 ? ex.mark.column + 1 : 0;
    r.error({source, line, col}, "", "valid YAML", yaml_problem(ex));
    return finish(r, source);
  }
  for (const auto& o : overrides) r.apply_override(o);
  return finish(r, source);
}

LoadResult load_config(const std::string& path, const std::vector<std::string>& overrides) {
  const auto refused = [&path](const std::string& got) {
    // Built field by field: GCC 12 reports a false -Wmaybe-uninitialized on the nested braces.
    ConfigIssue issue;
    issue.origin.source = path;
    issue.expected = "a readable YAML file";
    issue.got = got;
    LoadResult out;
    out.errors.push_back(std::move(issue));
    return out;
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    return refused(std::string("a file that cannot be opened (") + std::strerror(err) + ")");
  }
  // A directory opens and reads as nothing, which would be every default.
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type != std::filesystem::file_type::regular) {
    return refused(type == std::filesystem::file_type::directory ? "a directory"
                                                                 : "not a regular file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path, overrides);
}

LoadResult apply_overrides(const DaemonConfig& base, const std::vector<std::string>& overrides) {
  Reader r;
  r.config = base;
  for (const auto& o : overrides) r.apply_override(o);
  return finish(r, "the configuration");
}

std::string to_yaml(const DaemonConfig& c) {
  Node root(YAML::NodeType::Map);
  for (const auto& f : schema()) {
    Node n;
    n.reset(root);
    std::string rest = f.key;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos;
         rest = rest.substr(dot + 1)) {
      Node child = n[rest.substr(0, dot)];
      n.reset(child);
    }
    n[rest] = f.write(c);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

int check_config(const std::string& path, const std::vector<std::string>& overrides) {
  const LoadResult r = load_config(path, overrides);
  if (!r.ok()) {
    std::cerr << r.describe() << '\n';
    std::cerr << path << ": " << r.errors.size() << " error" << (r.errors.size() == 1 ? "" : "s")
              << "; the daemon would not start\n";
    return 1;
  }
  std::cout << path << ": configuration OK\n";
  return 0;
}

}  // namespace uavtrack::config
