#include "detect_suite.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "detection_config.hpp"
#include "replay.hpp"
#include "tum_reader.hpp"
#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::detect_cli {

namespace {
constexpr double kMaxLatencyS = 1.0;  // the figures asked for
constexpr double kMaxErrorM = 0.2;

// Records the detector's starts and the first estimate after each.
class StartRecorder final : public pipeline::StateSink {
 public:
  struct Start {
    core::TimeNs t_ns = 0;
    std::optional<core::TimeNs> estimate_t_ns;
    Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
  };
  void on_state(const pipeline::PublishedState& s) override {
    if (s.origin == pipeline::TrackOrigin::detect && s.started_t_ns != last_start_) {
      last_start_ = s.started_t_ns;
      starts.push_back(Start{s.started_t_ns, std::nullopt, Eigen::Vector3d::Zero()});
    }
    if (!starts.empty() && !starts.back().estimate_t_ns && s.state.has_estimate &&
        s.state.t_ns > starts.back().t_ns) {
      starts.back().estimate_t_ns = s.state.t_ns;
      starts.back().estimate = s.state.position;
    }
  }
  std::vector<Start> starts;

 private:
  core::TimeNs last_start_ = 0;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fmt(const std::optional<double>& v, const char* f = "%.2f") {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, f, *v);
  return b;
}
}  // namespace

std::vector<std::string> suite_tracks(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    const std::string suffix = ".info.json";
    if (f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(f.substr(0, f.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<TrackFigures> evaluate_track(const std::string& dir, const std::string& name,
                                           const config::DaemonConfig& cfg, std::string& error) {
  const std::string base = dir + "/" + name;
  const std::string info_text = read_text(base + ".info.json");
  if (info_text.empty()) {
    error = base + ".info.json: missing or empty";
    return std::nullopt;
  }
  std::string why;
  const auto info = parse_track_info(info_text, why);
  if (!info) {
    error = base + ".info.json: " + why;
    return std::nullopt;
  }
  pipeline::TumTrajectory truth;
  if (info->uav_present) {
    truth = pipeline::read_tum(base + ".gt.tum");
    if (!truth.error.empty()) {
      error = truth.error;
      return std::nullopt;
    }
  }
  StartRecorder recorder;
  replay::ReplayRequest q;
  q.capture = base + ".pcap";
  q.pipeline.tracker = config::tracker_config(cfg);
  q.pipeline.scan = cfg.scan;
  q.pipeline.detection = config::detection_config(cfg);
  if (!q.pipeline.detection.detector_error.empty()) {
    error = q.pipeline.detection.detector_error;
    return std::nullopt;
  }
  q.pipeline.detection.enabled = true;
  q.progress = false;
  q.sinks.push_back(&recorder);
  const replay::ReplayResult r = replay::run_replay(q);
  if (r.exit_code == 2) {
    error = r.error;
    return std::nullopt;
  }

  TrackFigures f;
  f.name = name;
  f.info = *info;
  f.runs = r.pipeline.detection.runs;
  const auto since_t0 = [&](core::TimeNs t) { return core::to_seconds(t - info->sensor_t0_ns); };
  for (const auto& s : recorder.starts) {
    TrackStart ts;
    ts.t_s = since_t0(s.t_ns);
    if (s.estimate_t_ns && !truth.poses.empty()) {
      if (const auto p = core::interpolate(truth.poses, *s.estimate_t_ns))
        ts.error_m = (s.estimate - *p).norm();
    }
    f.starts.push_back(ts);
  }
  if (!info->uav_present) {
    f.pass = f.starts.empty();
    f.verdict = f.pass ? "no track started"
                       : std::to_string(f.starts.size()) + " track(s) started without a UAV";
    return f;
  }
  bool ok = true;
  std::string verdict;
  if (!info->first_visible_s) {
    ok = false;
    verdict = "the UAV is never visible";
  } else if (f.starts.empty()) {
    ok = false;
    verdict = "no track started";
  } else {
    f.latency_s = f.starts.front().t_s - *info->first_visible_s;
    f.error_m = f.starts.front().error_m;
    ok = *f.latency_s <= kMaxLatencyS && f.error_m && *f.error_m <= kMaxErrorM;
    verdict = "started " + fmt(f.latency_s) + " s after first visible, " + fmt(f.error_m) +
              " m from the truth";
  }
  for (const auto& [from, to] : info->hidden_s) {
    std::optional<double> back;
    for (const auto& s : f.starts)
      if (s.t_s >= from) {
        back = s.t_s - to;
        break;
      }
    f.reacquire_s.push_back(back);
    ok = ok && back && *back <= kMaxLatencyS;
    verdict += "; hidden " + fmt(from, "%.1f") + "-" + fmt(to, "%.1f") + " s: back " +
               (back ? fmt(back) + " s after" : std::string("never"));
  }
  f.pass = ok;
  f.verdict = verdict;
  return f;
}

std::string figures_text(const std::vector<TrackFigures>& tracks) {
  std::string out;
  char line[512];
  int uav = 0, uav_pass = 0;
  for (const auto& t : tracks) {
    std::snprintf(line, sizeof line, "%-28s %s  %s (%zu starts, %llu runs)\n", t.name.c_str(),
                  t.pass ? "PASS" : "FAIL", t.verdict.c_str(), t.starts.size(),
                  static_cast<unsigned long long>(t.runs));
    out += line;
    if (t.info.uav_present && t.info.hidden_s.empty()) {
      ++uav;
      uav_pass += t.pass ? 1 : 0;
    }
  }
  std::snprintf(line, sizeof line, "UAV tracks started within 1 s and 0.2 m: %d/%d\n", uav_pass,
                uav);
  out += line;
  return out;
}

std::string figures_json(const std::vector<TrackFigures>& tracks) {
  std::string out = "{\"tracks\": [";
  char b[512];
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const auto& t = tracks[i];
    const auto num = [](const std::optional<double>& v) {
      if (!v) return std::string("null");
      char x[32];
      std::snprintf(x, sizeof x, "%.4f", *v);
      return std::string(x);
    };
    std::snprintf(b, sizeof b,
                  "%s{\"name\": \"%s\", \"uav\": %s, \"pass\": %s, \"starts\": %zu, "
                  "\"runs\": %llu, \"first_visible_s\": %s, \"latency_s\": %s, \"error_m\": %s, "
                  "\"reacquire_s\": [",
                  i ? ", " : "", t.name.c_str(), t.info.uav_present ? "true" : "false",
                  t.pass ? "true" : "false", t.starts.size(),
                  static_cast<unsigned long long>(t.runs), num(t.info.first_visible_s).c_str(),
                  num(t.latency_s).c_str(), num(t.error_m).c_str());
    out += b;
    for (std::size_t k = 0; k < t.reacquire_s.size(); ++k)
      out += (k ? ", " : "") + num(t.reacquire_s[k]);
    out += "]}";
  }
  out += "]}\n";
  return out;
}

std::string figures_markdown(const std::vector<TrackFigures>& tracks, double bench_ms_mean,
                             double bench_ms_max, const std::string& command) {
  std::string out = "## Automatic initialisation (built-in detector)\n\n";
  out += "Measured with `" + command + "` on the simulator's captures.\n";
  out += "A track passes when the detector starts it at most 1 s after the UAV's first appearance ";
  out += "(`first_visible_s`) and its first estimate is within 0.2 m of the truth; a UAV-free ";
  out += "scene passes when no track starts; a forced loss passes when the track comes back at ";
  out += "most 1 s after the UAV reappears.\n\n";
  out +=
      "| track | result | first visible (s) | started after (s) | error (m) | back after loss (s) "
      "| "
      "starts |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& t : tracks) {
    std::string back;
    for (const auto& r : t.reacquire_s) back += (back.empty() ? "" : ", ") + fmt(r);
    out += "| " + t.name + " | " + (t.pass ? "pass" : "FAIL") + " | " +
           fmt(t.info.first_visible_s) + " | " + fmt(t.latency_s) + " | " + fmt(t.error_m, "%.3f") +
           " | " + (back.empty() ? "-" : back) + " | " + std::to_string(t.starts.size()) + " |\n";
  }
  out += "\n" + figures_text(tracks).substr(figures_text(tracks).rfind("UAV tracks"));
  if (bench_ms_mean > 0.0) {
    char b[200];
    std::snprintf(
        b, sizeof b,
        "\nOne detection run (range image of 30 scans + built-in detector, as the pipeline "
        "runs it): %.1f ms mean, %.1f ms max (`uavtrack-bench detect`).\n",
        bench_ms_mean, bench_ms_max);
    out += b;
  }
  return out;
}

}  // namespace uavtrack::detect_cli
