#include "eval_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>

#include "recorded_points.hpp"
#include "tum_reader.hpp"
#include "uavtrack/core/trajectory_alignment.hpp"
#include "uavtrack/recording/bag_recording.hpp"

namespace uavtrack::eval {

namespace fs = std::filesystem;

CaptureList find_suite(const std::string& dir) {
  CaptureList out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    out.error = dir + ": not a directory (expected the --out folder of uavtrack sim --suite)";
    return out;
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path p = entry.path();
    if (p.extension() != ".pcap") continue;
    const std::string name = p.stem().string();
    const fs::path truth = p.parent_path() / (name + ".gt.tum");
    if (!fs::exists(truth)) {
      out.error = p.string() + ": no ground truth beside it (expected " + truth.string() + ")";
      out.captures.clear();
      return out;
    }
    const fs::path info = p.parent_path() / (name + ".info.json");
    out.captures.push_back(
        {name, p.string(), truth.string(), fs::exists(info) ? info.string() : std::string{}});
  }
  std::sort(out.captures.begin(), out.captures.end(),
            [](const EvalCapture& a, const EvalCapture& b) { return a.name < b.name; });
  if (out.captures.empty() && out.error.empty()) out.error = dir + ": no .pcap files in it";
  return out;
}

namespace {

// The text after "key": in a flat JSON object, or nullopt when the key is absent.
std::optional<std::string> json_value(const std::string& text, const std::string& key) {
  const std::size_t k = text.find("\"" + key + "\"");
  if (k == std::string::npos) return std::nullopt;
  const std::size_t colon = text.find(':', k);
  if (colon == std::string::npos) return std::nullopt;
  const std::size_t b = text.find_first_not_of(" \t\r\n", colon + 1);
  if (b == std::string::npos) return std::string{};
  const std::size_t e = text.find_first_of(",}\r\n", b);
  return text.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

}  // namespace

VisibleStart read_visible_start(const std::string& info_json) {
  VisibleStart v;
  std::ifstream in(info_json);
  if (!in) {
    v.error = info_json + ": cannot be read";
    return v;
  }
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  for (const char* key : {"first_visible_s", "known_start_s"}) {
    const auto f = json_value(text, key);
    if (!f || *f == "null") continue;
    char* end = nullptr;
    const double s = std::strtod(f->c_str(), &end);
    if (end == f->c_str() || !std::isfinite(s) || s < 0.0) {
      v.error = info_json + ": " + key + " is '" + *f + "' (expected seconds >= 0 or null)";
      return v;
    }
    (std::string_view(key) == "known_start_s" ? v.known_start_s : v.first_visible_s) = s;
  }
  if (const auto t = json_value(text, "sensor_t0_ns")) {
    char* end = nullptr;
    const long long ns = std::strtoll(t->c_str(), &end, 10);
    if (end == t->c_str()) {
      v.error = info_json + ": sensor_t0_ns is '" + *t + "' (expected an integer of ns)";
      return v;
    }
    v.sensor_t0_ns = ns;
  }
  return v;
}

KnownStart known_start(const EvalCapture& c, const core::ScanAssemblerConfig& scan,
                       const driver::CaptureFilter& filter) {
  KnownStart s;
  LoadedTruth truth = load_truth(c);
  if (!truth.error.empty()) {
    s.error = truth.error;
    return s;
  }
  const std::string truth_name = c.truth_topic.empty() ? c.truth : c.truth_topic;
  if (truth.poses.size() < 2) {
    s.no_truth = truth.poses.empty();
    s.error = truth_name + (s.no_truth ? ": no pose (a capture without a UAV has nothing to score)"
                                       : ": one pose (expected a trajectory)");
    return s;
  }
  const core::TimeNs p = scan.period_ns;
  const auto floor_to_period = [p](core::TimeNs t) {
    return (t >= 0 ? t / p : (t - p + 1) / p) * p;
  };
  if (!c.info.empty()) {
    const VisibleStart v = read_visible_start(c.info);
    if (!v.error.empty()) {
      s.error = v.error;
      return s;
    }
    // The known start is where the UAV is first seen (or where the suite says to start a UAV
    // too far to be "visible"): before that no method has anything to track, so the run and its
    // score begin there (the track start is the truth's first pose when the file gives no
    // sensor_t0_ns).
    const core::TimeNs t0 = v.sensor_t0_ns.value_or(truth.poses.front().t_ns);
    const auto at = [&](double seconds) {
      return floor_to_period(t0 + static_cast<core::TimeNs>(seconds * 1e9));
    };
    if (v.first_visible_s) s.visible_ns = at(*v.first_visible_s);
    if (const auto start = v.known_start_s ? v.known_start_s : v.first_visible_s) {
      s.first_visible_s = start;
      s.start_ns = at(*start);
    }
  }
  recording::RecordingOptions options{filter, c.topic};
  recording::OpenedRecording opened = recording::open_recording(c.pcap, options);
  if (!opened.source) {
    s.error = opened.error;
    return s;
  }
  pipeline::RecordedPoints points(*opened.source);
  std::span<const core::Point> batch;
  bool found = false;
  while (!found && points.next(batch)) found = !batch.empty();
  if (!found) {
    s.error = c.pcap + ": no points (" +
              (opened.source->kind() == recording::RecordingKind::ros1_bag
                   ? std::string("on the LiDAR topic")
                   : "no point packet to the data port " + std::to_string(filter.data_port)) +
              ")" + (opened.source->error().empty() ? "" : " (" + opened.source->error() + ")");
    return s;
  }
  const core::TimeNs t = batch.front().t_ns;
  s.first_scan_ns = std::max(floor_to_period(t), s.start_ns.value_or(floor_to_period(t))) + p;
  const auto* bag = dynamic_cast<const recording::BagRecording*>(opened.source.get());
  s.offset = guess_offset(c, truth, bag ? bag->receive_minus_sensor_ns() : std::nullopt, t);
  s.world_truth = truth.world_frame;
  if (s.world_truth) {
    s.truth_world = truth.poses;
    // In the sensor frame when the transform is known; else only times are (the start comes from
    // init or detection, the score from a fitted transform).
    const auto given = given_transform(c);
    s.truth = core::transform_truth(truth.poses, s.offset.offset_ns,
                                    given.value_or(core::RigidTransform{}));
    s.detect_start = !given && !c.init;
  } else {
    s.truth = std::move(truth.poses);
  }
  if (c.init) {
    s.position = *c.init;  // the given start wins (at rest)
    return s;
  }
  if (s.detect_start) return s;
  const core::TimeNs t0 = std::clamp(s.first_scan_ns, s.truth.front().t_ns, s.truth.back().t_ns);
  s.position = *core::interpolate(s.truth, t0);
  const core::TimeNs half = 50'000'000;
  const core::TimeNs a = std::max(t0 - half, s.truth.front().t_ns);
  const core::TimeNs b = std::min(t0 + half, s.truth.back().t_ns);
  if (b > a)
    s.velocity =
        (*core::interpolate(s.truth, b) - *core::interpolate(s.truth, a)) / core::to_seconds(b - a);
  return s;
}

double mean_turn_rate(const std::vector<core::TimedPosition>& truth, double step_s,
                      double min_speed_mps) {
  if (truth.size() < 2) return 0.0;
  const auto step = static_cast<core::TimeNs>(step_s * 1e9);
  double turned = 0.0, moving_s = 0.0;
  std::optional<double> last_heading;
  for (core::TimeNs t = truth.front().t_ns; t + step <= truth.back().t_ns; t += step) {
    const Eigen::Vector3d d = *core::interpolate(truth, t + step) - *core::interpolate(truth, t);
    const double speed = d.head<2>().norm() / step_s;
    if (speed < min_speed_mps) {
      last_heading.reset();
      continue;
    }
    const double heading = std::atan2(d.y(), d.x());
    if (last_heading) {
      double dh = heading - *last_heading;
      dh = std::remainder(dh, 2.0 * std::numbers::pi);
      turned += std::abs(dh);
      moving_s += step_s;
    }
    last_heading = heading;
  }
  return moving_s > 0.0 ? turned / moving_s : 0.0;
}

}  // namespace uavtrack::eval
