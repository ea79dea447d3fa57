// Reading a suite file. Every key is checked: an unknown key, a missing one, a wrong type or an
// out-of-range value is an error naming the file, line, key and the expected form.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "uavtrack/horizon/suite.hpp"

namespace uavtrack::horizon {

namespace {

class Reader {
 public:
  Reader(std::string source, std::vector<std::string>& errors)
      : source_(std::move(source)), errors_(errors) {}
  void error(const YAML::Node& at, const std::string& key, const std::string& expected,
             const std::string& got) {
    std::string out = source_;
    const YAML::Mark m = at.Mark();
    if (m.line >= 0) out += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
    out += ": " + key + ": expected " + expected;
    if (!got.empty()) out += ", got " + got;
    errors_.push_back(out);
  }
  static std::string text(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    return n.IsSequence() ? "a list" : "a map";
  }

 private:
  std::string source_;
  std::vector<std::string>& errors_;
};

// A YAML map whose keys are read one by one; the keys never read are reported as unknown.
class MapView {
 public:
  MapView(Reader& r, const YAML::Node& node, std::string path)
      : r_(r), node_(node), path_(std::move(path)) {
    ok_ = node.IsMap();
    if (!ok_) r_.error(node, path_.empty() ? "(top level)" : path_, "a map", Reader::text(node));
  }
  MapView(const MapView&) = delete;
  ~MapView() {
    if (!ok_) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>("");
      if (!used_.count(k))
        r_.error(kv.first, key(k), "one of the keys " + allowed(), "'" + k + "'");
    }
  }
  bool ok() const { return ok_; }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool has(const std::string& k) const {
    const YAML::Node& map = node_;
    return ok_ && map[k].IsDefined();
  }
  YAML::Node node(const std::string& k, bool required, const std::string& expected) {
    used_.insert(k);
    keys_.push_back(k);
    if (!ok_) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node_;  // const: looking a key up must not add it
    YAML::Node n = map[k];
    if (!n.IsDefined() && required) r_.error(node_, key(k), expected + " (missing)", "");
    return n;
  }
  void mark(const std::string& k) {
    used_.insert(k);
    keys_.push_back(k);
  }

  double number(const std::string& k, double lo, double hi, double def, bool required = true) {
    const std::string form = "a number in [" + fmt(lo) + ", " + fmt(hi) + "]";
    const YAML::Node n = node(k, required, form);
    if (!n.IsDefined()) return def;
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v < lo ||
        v > hi) {
      r_.error(n, key(k), form, Reader::text(n));
      return def;
    }
    return v;
  }
  std::optional<double> optional_number(const std::string& k, double lo, double hi) {
    if (!has(k)) {
      mark(k);
      return std::nullopt;
    }
    return number(k, lo, hi, lo);
  }
  std::int64_t integer(const std::string& k, std::int64_t lo, std::int64_t hi, std::int64_t def,
                       bool required = true) {
    const std::string form =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const YAML::Node n = node(k, required, form);
    if (!n.IsDefined()) return def;
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < lo || v > hi) {
      r_.error(n, key(k), form, Reader::text(n));
      return def;
    }
    return v;
  }
  std::uint8_t reflectivity(const std::string& k) {
    return static_cast<std::uint8_t>(integer(k, 0, 255, 50));
  }
  std::string word(const std::string& k, const std::vector<std::string>& choices,
                   bool required = true, const std::string& def = "") {
    std::string form = choices.empty() ? "a text" : "one of";
    for (const auto& c : choices) form += " " + c;
    const YAML::Node n = node(k, required, form);
    if (!n.IsDefined()) return def;
    if (!n.IsScalar()) {
      r_.error(n, key(k), form, Reader::text(n));
      return def;
    }
    const std::string v = n.Scalar();
    if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
      r_.error(n, key(k), form, Reader::text(n));
      return def;
    }
    return v;
  }
  // A list of `n` numbers.
  std::vector<double> numbers(const std::string& k, std::size_t count, double lo, double hi) {
    const std::string form =
        "[" + std::to_string(count) + " numbers in [" + fmt(lo) + ", " + fmt(hi) + "]]";
    const YAML::Node n = node(k, true, form);
    std::vector<double> out(count, 0.0);
    if (!n.IsDefined()) return out;
    bool good = n.IsSequence() && n.size() == count;
    for (std::size_t i = 0; good && i < count; ++i) {
      double v = 0.0;
      good = n[i].IsScalar() && YAML::convert<double>::decode(n[i], v) && std::isfinite(v) &&
             v >= lo && v <= hi;
      out[i] = v;
    }
    if (!good) r_.error(n, key(k), form, Reader::text(n));
    return out;
  }
  Reader& reader() { return r_; }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  std::string allowed() const {
    std::string s;
    for (const auto& k : keys_) s += (s.empty() ? "" : ", ") + k;
    return s;
  }
  Reader& r_;
  YAML::Node node_;
  std::string path_;
  bool ok_ = false;
  std::set<std::string> used_;
  std::vector<std::string> keys_;
};

constexpr double kBig = 1e4;

void read_pattern(MapView& m, ScanPatternConfig& p) {
  p.fov_horizontal_deg = m.number("fov_horizontal_deg", 1.0, 180.0, p.fov_horizontal_deg);
  p.fov_vertical_deg = m.number("fov_vertical_deg", 1.0, 90.0, p.fov_vertical_deg);
  p.lines = static_cast<int>(m.integer("lines", 1, 64, p.lines));
  p.azimuth_hz = m.number("azimuth_hz", 0.01, 1e5, p.azimuth_hz);
  p.elevation_hz = m.number("elevation_hz", 0.01, 1e6, p.elevation_hz);
  p.band_overlap = m.number("band_overlap", 0.1, 10.0, p.band_overlap);
  p.azimuth_phase_step = m.number("azimuth_phase_step", -1.0, 1.0, p.azimuth_phase_step);
  p.elevation_phase_step = m.number("elevation_phase_step", -1.0, 1.0, p.elevation_phase_step);
}

void read_noise(MapView& m, SensorNoiseConfig& n) {
  n.range_noise_m = m.number("range_noise_m", 0.0, 1.0, n.range_noise_m);
  n.angular_noise_deg = m.number("angular_noise_deg", 0.0, 5.0, n.angular_noise_deg);
  n.loss_probability = m.number("loss_probability", 0.0, 1.0, n.loss_probability);
  n.min_range_m = m.number("min_range_m", 0.0, 10.0, n.min_range_m);
  n.max_range_m = m.number("max_range_m", 1.0, 2000.0, n.max_range_m);
  n.range_at_10_percent_m = m.number("range_at_10_percent_m", 1.0, 2000.0, n.range_at_10_percent_m);
  n.false_alarm_probability =
      m.number("false_alarm_probability", 0.0, 0.1, n.false_alarm_probability);
  n.reflectivity_noise = m.number("reflectivity_noise", 0.0, 100.0, n.reflectivity_noise);
}

void read_segment(MapView& m, Segment& s) {
  static const std::vector<std::string> kinds{"hover",        "line",     "arc",
                                              "figure_eight", "approach", "retreat"};
  const std::string kind = m.word("kind", kinds, true, "line");
  const std::size_t index =
      static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
  s.kind = static_cast<SegmentKind>(index);
  const bool timed =
      s.kind == SegmentKind::hover || s.kind == SegmentKind::line || s.kind == SegmentKind::arc;
  if (timed) s.duration_s = m.number("duration_s", 0.001, 3600.0, 1.0);
  s.heading_deg = m.optional_number("heading_deg", -720.0, 720.0);
  if (s.kind != SegmentKind::hover) {
    s.speed_end_mps = m.optional_number("speed_end_mps", 0.0, 100.0);
    s.climb_end_mps = m.optional_number("climb_end_mps", -50.0, 50.0);
  }
  if (s.kind == SegmentKind::arc) {
    s.turn_rate_deg_s = m.optional_number("turn_rate_deg_s", -720.0, 720.0);
    s.radius_m = m.optional_number("radius_m", 0.01, kBig);
    if (s.radius_m) s.turn_left = m.word("turn", {"left", "right"}) == "left";
  }
  if (s.kind == SegmentKind::figure_eight) {
    s.radius_m = m.number("radius_m", 0.01, kBig, 1.0);
    s.laps = static_cast<int>(m.integer("laps", 1, 100, 1));
  }
  if (s.kind == SegmentKind::approach || s.kind == SegmentKind::retreat)
    s.range_m = m.number("range_m", 0.0, kBig, 1.0);
}

void read_trajectory(MapView& m, TrajectorySpec& t, bool on_ground) {
  const auto start = m.numbers("start", on_ground ? 2 : 3, -kBig, kBig);
  t.start = Eigen::Vector3d(start[0], start[1], on_ground ? 0.0 : start[2]);
  t.heading_deg = m.number("heading_deg", -720.0, 720.0, 0.0);
  t.speed_mps = m.number("speed_mps", 0.0, 100.0, 0.0);
  t.climb_mps = on_ground ? 0.0 : m.number("climb_mps", -50.0, 50.0, 0.0);
  const YAML::Node list = m.node("segments", true, "a list of segments");
  if (!list.IsDefined()) return;
  if (!list.IsSequence()) {
    m.reader().error(list, m.key("segments"), "a list of segments", Reader::text(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapView s(m.reader(), list[i], m.key("segments") + "[" + std::to_string(i) + "]");
    if (!s.ok()) continue;
    Segment seg;
    read_segment(s, seg);
    t.segments.push_back(seg);
  }
}

template <typename Item, typename Fn>
void read_list(MapView& m, const std::string& k, std::vector<Item>& out, Fn&& read_one) {
  const YAML::Node list = m.node(k, true, "a list (may be [])");
  if (!list.IsDefined()) return;
  if (!list.IsSequence()) {
    m.reader().error(list, m.key(k), "a list (may be [])", Reader::text(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapView item(m.reader(), list[i], m.key(k) + "[" + std::to_string(i) + "]");
    if (!item.ok()) continue;
    Item x;
    read_one(item, x);
    out.push_back(std::move(x));
  }
}

void read_scene(MapView& m, SceneSpec& s) {
  Enclosure& e = s.enclosure;
  e.hall = m.word("kind", {"hall", "field"}) == "hall";
  e.ground_z = m.number("ground_z_m", -100.0, 0.0, e.ground_z);
  {
    MapView r(m.reader(), m.node("reflectivity", true, "a map"), m.key("reflectivity"));
    e.floor_reflectivity = r.reflectivity("floor");
    if (e.hall) {
      e.wall_reflectivity = r.reflectivity("walls");
      e.ceiling_reflectivity = r.reflectivity("ceiling");
    }
  }
  if (e.hall) {
    MapView w(m.reader(), m.node("walls", true, "a map"), m.key("walls"));
    const auto lo = w.numbers("min_xy", 2, -kBig, kBig);
    const auto hi = w.numbers("max_xy", 2, -kBig, kBig);
    e.lo = Eigen::Vector3d(lo[0], lo[1], e.ground_z);
    e.hi = Eigen::Vector3d(hi[0], hi[1], w.number("ceiling_z_m", 0.1, 1000.0, 8.0));
    if (w.ok() && !(lo[0] < 0.0 && hi[0] > 0.0 && lo[1] < 0.0 && hi[1] > 0.0))
      m.reader().error(m.node("walls", true, "a map"), w.key("min_xy"),
                       "walls around the sensor (min_xy < 0 < max_xy)", "");
  }
  read_list(m, "poles", s.poles, [](MapView& v, PoleSpec& p) {
    p.x = v.number("x", -kBig, kBig, 0.0);
    p.y = v.number("y", -kBig, kBig, 0.0);
    p.radius_m = v.number("radius_m", 0.005, 10.0, 0.1);
    p.height_m = v.number("height_m", 0.01, 200.0, 3.0);
    p.reflectivity = v.reflectivity("reflectivity");
  });
  read_list(m, "boxes", s.boxes, [](MapView& v, BoxSpec& b) {
    b.x = v.number("x", -kBig, kBig, 0.0);
    b.y = v.number("y", -kBig, kBig, 0.0);
    b.yaw_deg = v.number("yaw_deg", -720.0, 720.0, 0.0);
    const auto size = v.numbers("size", 3, 0.01, 1000.0);
    b.size = Eigen::Vector3d(size[0], size[1], size[2]);
    b.reflectivity = v.reflectivity("reflectivity");
  });
  read_list(m, "people", s.people, [](MapView& v, PersonSpec& p) {
    p.x = v.number("x", -kBig, kBig, 0.0);
    p.y = v.number("y", -kBig, kBig, 0.0);
    p.height_m = v.number("height_m", 0.3, 2.5, 1.75);
    p.reflectivity = v.reflectivity("reflectivity");
  });
  read_list(m, "movers", s.movers, [](MapView& v, MoverSpec& p) {
    p.name = v.word("name", {});
    p.kind = v.word("kind", {"person", "box"}) == "box" ? MoverKind::box : MoverKind::person;
    if (p.kind == MoverKind::person) {
      p.height_m = v.number("height_m", 0.3, 2.5, 1.75);
    } else {
      const auto size = v.numbers("size", 3, 0.01, 100.0);
      p.size = Eigen::Vector3d(size[0], size[1], size[2]);
    }
    p.reflectivity = v.reflectivity("reflectivity");
    MapView t(v.reader(), v.node("trajectory", true, "a map"), v.key("trajectory"));
    if (t.ok()) read_trajectory(t, p.trajectory, true);
  });
}

void read_uav(MapView& m, UavSpec& u) {
  u.shape.span_m = m.number("span_m", 0.1, 2.0, u.shape.span_m);
  u.shape.body_reflectivity = m.reflectivity("body_reflectivity");
  u.shape.rotor_reflectivity = m.reflectivity("rotor_reflectivity");
  u.shape.rotor_pass_probability = m.number("rotor_pass_probability", 0.0, 1.0, 0.7);
  const YAML::Node hidden = m.node("hidden", true, "a list of [from_s, to_s] (may be [])");
  if (hidden.IsDefined()) {
    bool good = hidden.IsSequence();
    for (std::size_t i = 0; good && i < hidden.size(); ++i) {
      double a = 0.0, b = 0.0;
      good = hidden[i].IsSequence() && hidden[i].size() == 2 &&
             YAML::convert<double>::decode(hidden[i][0], a) &&
             YAML::convert<double>::decode(hidden[i][1], b) && a >= 0.0 && b > a;
      if (good) u.hidden.push_back({a, b});
    }
    if (!good)
      m.reader().error(hidden, m.key("hidden"), "a list of [from_s, to_s] with 0 <= from < to",
                       Reader::text(hidden));
  }
  MapView t(m.reader(), m.node("trajectory", true, "a map"), m.key("trajectory"));
  if (t.ok()) read_trajectory(t, u.trajectory, false);
}

driver::DataType read_data_type(MapView& m, const std::string& k) {
  const YAML::Node n = m.node(k, false, "a point data type (0-5, 7, 8)");
  const auto type = m.integer(k, 0, 8, 2);
  if (type == 6) m.reader().error(n, m.key(k), "a point data type (0-5, 7, 8)", "'6' (IMU)");
  return static_cast<driver::DataType>(type);
}

void read_track_sensor(MapView& m, TrackSensor& s) {
  if (m.has("data_type"))
    s.data_type = read_data_type(m, "data_type");
  else
    m.mark("data_type");
  if (m.has("timestamp"))
    s.timestamp = m.word("timestamp", {"none", "ptp"}) == "ptp" ? driver::TimestampType::ptp
                                                                : driver::TimestampType::none;
  else
    m.mark("timestamp");
  if (m.has("t0_ns"))
    s.t0_ns = m.integer("t0_ns", 0, INT64_MAX / 2, 0);
  else
    m.mark("t0_ns");
  s.packet_loss = m.number("packet_loss", 0.0, 0.9, 0.0, false);
}

void read_document(Reader& r, const YAML::Node& root, SuiteSpec& s) {
  MapView top(r, root, "");
  if (!top.ok()) return;
  s.name = top.word("suite", {});
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 0, INT64_MAX, 1));
  s.truth_rate_hz = top.number("truth_rate_hz", 100.0, 10000.0, s.truth_rate_hz);
  s.capture_t0_ns = top.integer("capture_t0_ns", 0, INT64_MAX, s.capture_t0_ns);
  {
    MapView sensor(r, top.node("sensor", true, "a map"), "sensor");
    s.data_type = read_data_type(sensor, "data_type");
    s.sensor.record_interval_ns = driver::layout_of(s.data_type).record_interval_ns;
    s.sensor.t0_ns = sensor.integer("t0_ns", 0, INT64_MAX / 2, s.sensor.t0_ns);
    MapView pattern(r, sensor.node("pattern", true, "a map"), "sensor.pattern");
    if (pattern.ok()) read_pattern(pattern, s.sensor.pattern);
    MapView noise(r, sensor.node("noise", true, "a map"), "sensor.noise");
    if (noise.ok()) read_noise(noise, s.sensor.noise);
  }
  {
    MapView scenes(r, top.node("scenes", true, "a map of named scenes"), "scenes");
    if (scenes.ok()) {
      for (const auto& kv : root["scenes"]) {
        const std::string name = kv.first.as<std::string>("");
        MapView one(r, kv.second, "scenes." + name);
        scenes.mark(name);
        if (!one.ok()) continue;
        SceneSpec scene;
        scene.name = name;
        read_scene(one, scene);
        s.scenes[name] = std::move(scene);
      }
    }
  }
  const YAML::Node tracks = top.node("tracks", true, "a list of tracks");
  if (!tracks.IsDefined()) return;
  if (!tracks.IsSequence() || tracks.size() == 0) {
    r.error(tracks, "tracks", "a list of tracks", Reader::text(tracks));
    return;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const std::string path = "tracks[" + std::to_string(i) + "]";
    MapView t(r, tracks[i], path);
    if (!t.ok()) continue;
    TrackSpec track;
    track.name = t.word("name", {});
    const bool safe = !track.name.empty() &&
                      track.name.find_first_not_of(
                          "abcdefghijklmnopqrstuvwxyz"
                          "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.") == std::string::npos &&
                      track.name[0] != '.';
    if (!safe)
      r.error(tracks[i]["name"], path + ".name", "a file name of letters, digits, - _ .",
              Reader::text(tracks[i]["name"]));
    else if (!names.insert(track.name).second)
      r.error(tracks[i]["name"], path + ".name", "a name no other track has",
              Reader::text(tracks[i]["name"]));
    track.description = t.word("description", {});
    track.scene = t.word("scene", {});
    if (!track.scene.empty() && !s.scenes.count(track.scene) && root["scenes"].IsMap())
      r.error(tracks[i]["scene"], path + ".scene",
              "the name of a scene under scenes:", Reader::text(tracks[i]["scene"]));
    track.duration_s = t.number("duration_s", 0.01, 3600.0, 10.0);
    track.known_start_s = t.optional_number("known_start_s", 0.0, track.duration_s);
    if (t.has("sensor")) {
      MapView ts(r, t.node("sensor", false, "a map"), path + ".sensor");
      if (ts.ok()) read_track_sensor(ts, track.sensor);
    } else {
      t.mark("sensor");
    }
    const YAML::Node uav = t.node("uav", true, "a map, or none");
    if (uav.IsScalar() && uav.Scalar() == "none") {
      track.uav.present = false;
    } else if (uav.IsDefined()) {
      MapView u(r, uav, path + ".uav");
      if (u.ok()) read_uav(u, track.uav);
    }
    s.tracks.push_back(std::move(track));
  }
}

}  // namespace

SuiteLoad load_suite_text(const std::string& yaml_text, const std::string& source) {
  SuiteLoad out;
  SuiteSpec suite;
  Reader r(source, out.errors);
  try {
    read_document(r, YAML::Load(yaml_text), suite);
  } catch (const YAML::Exception& e) {
    std::string where = source;
    if (e.mark.line >= 0)
      where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    out.errors.push_back(where + ": expected valid YAML, got " + e.msg);
  }
  // Trajectories that cannot be flown, and tracks longer than their flight.
  for (std::size_t i = 0; out.errors.empty() && i < suite.tracks.size(); ++i) {
    const TrackSpec& t = suite.tracks[i];
    std::string error;
    const auto scene = build_scene(suite.scenes.at(t.scene), t.uav, error);
    if (!scene) {
      out.errors.push_back(source + ": tracks[" + std::to_string(i) + "] (" + t.name +
                           "): " + error);
      continue;
    }
    for (const Body& b : scene->bodies()) {
      if (b.role == BodyRole::fixed) continue;
      const double flown = b.trajectory.duration_s();
      if (flown + 1e-6 < t.duration_s)
        out.errors.push_back(source + ": tracks[" + std::to_string(i) + "] (" + t.name + "): " +
                             (b.role == BodyRole::uav ? std::string("uav")
                                                      : "scenes." + t.scene + " mover " + b.name) +
                             ".trajectory.segments: expected segments covering duration_s " +
                             std::to_string(t.duration_s) + " s, got " + std::to_string(flown) +
                             " s");
    }
  }
  if (out.errors.empty()) out.suite = std::move(suite);
  return out;
}

SuiteLoad load_suite_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    SuiteLoad out;
    out.errors.push_back(path + ": expected a readable YAML file, got nothing (cannot open)");
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_suite_text(text.str(), path);
}

}  // namespace uavtrack::horizon
