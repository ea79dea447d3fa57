#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>

#include "config_cli.hpp"
#include "daemon_config.hpp"

using namespace uavtrack::config;

namespace {

// The error, which the test expects to be the only one (a copy: r is often a temporary).
ConfigIssue only_error(const LoadResult& r) {
  INFO(r.describe());
  REQUIRE(r.errors.size() == 1);
  return r.errors.front();
}

void leaf_keys(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      leaf_keys(kv.second, key, out);
    } else {
      out.insert(key);
    }
  }
}

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/uavtrack-config-XXXXXX";
    const int fd = mkstemp(name);
    REQUIRE(fd >= 0);
    ::close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

TEST_CASE("the shipped configuration loads and holds exactly the defaults") {
  const LoadResult r = load_config(UAVTRACK_SHIPPED_CONFIG);
  INFO(r.describe());
  REQUIRE(r.ok());
  CHECK(to_yaml(r.config) == to_yaml(DaemonConfig{}));
  CHECK(r.config.lcm.state_channel == "UAVTRACK_STATE");
  CHECK(r.config.lcm.status_channel == "UAVTRACK_STATUS");
  CHECK(r.config.lcm.command_channel == "UAVTRACK_CMD");
  CHECK(check_config(UAVTRACK_SHIPPED_CONFIG) == 0);
}

TEST_CASE("the shipped configuration names every key there is") {
  std::set<std::string> shipped, all;
  leaf_keys(YAML::LoadFile(UAVTRACK_SHIPPED_CONFIG), "", shipped);
  leaf_keys(YAML::Load(to_yaml(DaemonConfig{})), "", all);
  CHECK(shipped == all);
}

TEST_CASE("an empty file gives the defaults, and the defaults are valid") {
  const LoadResult r = parse_config("", "empty.yaml");
  REQUIRE(r.ok());
  CHECK(validate(DaemonConfig{}).empty());
  CHECK(to_yaml(r.config) == to_yaml(DaemonConfig{}));
}

TEST_CASE("values are read into the configuration") {
  const LoadResult r = parse_config(R"(device:
  broadcast_code: 0TFDG3B006H2Z11
  host_ip: 192.168.1.5
  data_port: 56010
tracker:
  model: kf_cv
  fusion: weighted
  ast: {min_scans: 2, max_scans: 4}
  window_policy:
    uav_size_m: 0.6
scan:
  period_s: 0.02
track:
  init_mode: position
  start_position: [1, 2.5, -3]
lcm:
  url: udpm://239.255.76.67:7667?ttl=1
  state_channel: MY_STATE
log:
  level: debug
)",
                                    "x.yaml");
  INFO(r.describe());
  REQUIRE(r.ok());
  const DaemonConfig& c = r.config;
  CHECK(c.device.broadcast_code == "0TFDG3B006H2Z11");
  CHECK(c.device.host_ip == "192.168.1.5");
  CHECK(c.device.data_port == 56010);
  CHECK(c.tracker.model == uavtrack::core::MotionModel::kf_cv);
  CHECK(c.tracker.fusion == uavtrack::core::FusionMethod::weighted);
  CHECK(c.tracker.ast.min_scans == 2);
  CHECK(c.tracker.ast.max_scans == 4);
  CHECK(c.tracker.window_policy.uav_size_m == 0.6);
  CHECK(c.scan.period_ns == 20'000'000);
  CHECK(tracker_config(c).window_policy.scan_period_s == Approx(0.02));
  CHECK(c.track.init_mode == InitMode::position);
  REQUIRE(c.track.start_position);
  CHECK(*c.track.start_position == Eigen::Vector3d(1, 2.5, -3));
  CHECK(c.lcm.url == "udpm://239.255.76.67:7667?ttl=1");
  CHECK(c.lcm.state_channel == "MY_STATE");
  CHECK(c.log_level == "debug");
  CHECK(uavtrack::core::validate(tracker_config(c)).empty());
}

TEST_CASE("an unknown key names the file, line, key and the keys that exist") {
  const ConfigIssue e =
      only_error(parse_config("tracker:\n  model: kf_cv\n  windw_capacity: 40\n", "a.yaml"));
  CHECK(e.origin.source == "a.yaml");
  CHECK(e.origin.line == 3);
  CHECK(e.origin.column == 3);
  CHECK(e.key == "tracker.windw_capacity");
  CHECK_THAT(e.expected, Catch::Contains("window_capacity"));
  CHECK_THAT(e.got, Catch::Contains("unknown key 'windw_capacity'"));
  CHECK_THAT(e.message(), Catch::StartsWith("a.yaml:3:3: tracker.windw_capacity: expected"));
}

TEST_CASE("an unknown section is an unknown key") {
  const ConfigIssue e =
      only_error(parse_config("lcm:\n  url: memq://\ntrackr:\n  model: kf_cv\n", "b.yaml"));
  CHECK(e.origin.line == 3);
  CHECK(e.key == "trackr");
  CHECK_THAT(e.expected, Catch::Contains("tracker"));
}

TEST_CASE("a wrong type names the file, line, key and expected form") {
  SECTION("text for a number") {
    const ConfigIssue e = only_error(parse_config("tracker:\n  lost_after_s: soon\n", "c.yaml"));
    CHECK(e.origin.line == 2);
    CHECK(e.origin.column == 17);
    CHECK(e.key == "tracker.lost_after_s");
    CHECK(e.expected == "a number");
    CHECK(e.got == "'soon'");
  }
  SECTION("a fraction for an integer") {
    const ConfigIssue e =
        only_error(parse_config("tracker:\n  ast:\n    max_scans: 2.5\n", "c.yaml"));
    CHECK(e.origin.line == 3);
    CHECK(e.key == "tracker.ast.max_scans");
    CHECK(e.expected == "an integer");
  }
  SECTION("an unknown word for a choice") {
    const ConfigIssue e = only_error(parse_config("tracker:\n  model: ukf\n", "c.yaml"));
    CHECK(e.key == "tracker.model");
    CHECK(e.expected == "one of imm, ekf_ctrv, kf_cv");
    CHECK(e.got == "'ukf'");
  }
  SECTION("a number for a boolean") {
    const ConfigIssue e = only_error(parse_config("device:\n  imu: 3\n", "c.yaml"));
    CHECK(e.key == "device.imu");
    CHECK(e.expected == "true or false");
  }
  SECTION("two numbers for a position") {
    const ConfigIssue e = only_error(parse_config("track:\n  start_position: [1, 2]\n", "c.yaml"));
    CHECK(e.key == "track.start_position");
    CHECK_THAT(e.expected, Catch::StartsWith("a list of three numbers [x, y, z]"));
    CHECK(e.got == "a list of 2");
  }
  SECTION("a port out of its range") {
    const ConfigIssue e = only_error(parse_config("device:\n  data_port: 70000\n", "c.yaml"));
    CHECK(e.key == "device.data_port");
    CHECK(e.expected == "an integer in [0, 65535]");
    CHECK(e.got == "'70000'");
  }
  SECTION("a bad address") {
    const ConfigIssue e = only_error(parse_config("device:\n  host_ip: 192.168.1.300\n", "c.yaml"));
    CHECK(e.key == "device.host_ip");
    CHECK_THAT(e.expected, Catch::StartsWith("an IPv4 address"));
  }
  SECTION("a scalar for a section") {
    const ConfigIssue e = only_error(parse_config("tracker: fast\n", "c.yaml"));
    CHECK(e.key == "tracker");
    CHECK_THAT(e.expected, Catch::StartsWith("a mapping of "));
  }
  SECTION("a list for the document") {
    const ConfigIssue e = only_error(parse_config("- 1\n- 2\n", "c.yaml"));
    CHECK(e.key.empty());
    CHECK_THAT(e.expected, Catch::Contains("device"));
  }
}

TEST_CASE("an out-of-range value names the file, line, key and range (core's validate)") {
  SECTION("a window longer than the window capacity") {
    const ConfigIssue e =
        only_error(parse_config("tracker:\n  adt:\n    max_scans: 80\n", "d.yaml"));
    CHECK(e.origin.source == "d.yaml");
    CHECK(e.origin.line == 3);
    CHECK(e.key == "tracker.adt.max_scans");
    CHECK(e.expected == "an integer in [10, 50]");
    CHECK(e.got == "80");
    CHECK(e.message() ==
          "d.yaml:3:16: tracker.adt.max_scans: expected an integer in [10, 50], got 80");
  }
  SECTION("a negative decay rate") {
    const auto& e =
        only_error(parse_config("tracker:\n  weighting:\n    gamma_per_s: -1\n", "d.yaml"));
    CHECK(e.origin.line == 3);
    CHECK(e.key == "tracker.weighting.gamma_per_s");
    CHECK(e.expected == "a number in [0, 1000]");
  }

  SECTION("a scan period of a second and a half") {
    const ConfigIssue e = only_error(parse_config("scan:\n  period_s: 1.5\n", "d.yaml"));
    CHECK(e.key == "scan.period_s");
    CHECK(e.expected == "a number in [0.0001, 1]");
    CHECK(e.got == "1.5");
  }
  SECTION("a start position beyond the command bounds") {
    const ConfigIssue e = only_error(
        parse_config("track:\n  init_mode: position\n  start_position: [600, 0, 0]\n", "d.yaml"));
    CHECK(e.origin.line == 3);
    CHECK(e.key == "track.start_position");
    CHECK(e.expected == "a number in [-500, 500] for each of x, y, z");
  }
  SECTION("position mode without a position") {
    const ConfigIssue e = only_error(parse_config("track:\n  init_mode: position\n", "d.yaml"));
    CHECK(e.key == "track.start_position");
  }
  SECTION("the same channel twice") {
    const ConfigIssue e =
        only_error(parse_config("lcm:\n  status_channel: UAVTRACK_STATE\n", "d.yaml"));
    CHECK(e.origin.line == 2);
    CHECK(e.key == "lcm.status_channel");
  }
}

TEST_CASE("a NaN or an infinity is named as such") {
  SECTION("a NaN") {
    const ConfigIssue e = only_error(parse_config("tracker:\n  search_sigma: .nan\n", "d.yaml"));
    CHECK(e.key == "tracker.search_sigma");
    CHECK(e.expected == "a number");
    CHECK(e.got == "'.nan' (not a finite number)");
  }
  SECTION("an infinite scan period") {
    const ConfigIssue e = only_error(parse_config("scan:\n  period_s: -.inf\n", "d.yaml"));
    CHECK(e.key == "scan.period_s");
    CHECK(e.got == "'-.inf' (not a finite number)");
  }
  SECTION("a NaN in a position") {
    const ConfigIssue e =
        only_error(parse_config("track:\n  start_velocity: [1, .NaN, 2]\n", "d.yaml"));
    CHECK(e.key == "track.start_velocity");
    CHECK(e.got == "a list of 3 with '.NaN' (not a finite number)");
  }
}

TEST_CASE("the LCM URL is checked the way liblcm reads it") {
  SECTION("a port beyond 65535") {
    const ConfigIssue e =
        only_error(parse_config("lcm:\n  url: udpm://239.255.76.67:99999?ttl=0\n", "u.yaml"));
    CHECK(e.origin.line == 2);
    CHECK(e.key == "lcm.url");
    CHECK_THAT(e.expected, Catch::StartsWith("an LCM URL"));
    CHECK(e.got == "'udpm://239.255.76.67:99999?ttl=0' (port '99999' is not in 1-65535)");
  }
  SECTION("an unknown provider") {
    const ConfigIssue e = only_error(parse_config("lcm:\n  url: tcp://10.0.0.1:7667\n", "u.yaml"));
    CHECK_THAT(e.got, Catch::Contains("unknown provider 'tcp'"));
  }
  SECTION("not a URL") {
    const ConfigIssue e = only_error(parse_config("lcm:\n  url: multicast\n", "u.yaml"));
    CHECK_THAT(e.got, Catch::Contains("no provider"));
  }
  SECTION("commands switched off") {
    const LoadResult r = parse_config("lcm:\n  accept_commands: false\n", "u.yaml");
    REQUIRE(r.ok());
    CHECK_FALSE(r.config.lcm.accept_commands);
  }
}

TEST_CASE("a directory or a device as the configuration file is refused") {
  char name[] = "/tmp/uavtrack-config-dir-XXXXXX";
  REQUIRE(mkdtemp(name) != nullptr);
  const std::string dir = name;
  const LoadResult r = load_config(dir);
  ::rmdir(dir.c_str());
  CHECK(only_error(r).got == "a directory");
  const LoadResult null = load_config("/dev/null");
  CHECK(only_error(null).got == "not a regular file");
  CHECK(check_config("/dev/null") == 1);
}

TEST_CASE("every error is reported, in file order") {
  const LoadResult r = parse_config(
      "tracker:\n  model: ukf\n  bogus: 1\nlcm:\n  state_channel: \"has space\"\n", "e.yaml");
  REQUIRE(r.errors.size() == 3);
  CHECK(r.errors[0].origin.line == 2);
  CHECK(r.errors[1].origin.line == 3);
  CHECK(r.errors[2].origin.line == 5);
  CHECK(r.errors[2].key == "lcm.state_channel");
}

TEST_CASE("malformed YAML names the line") {
  const ConfigIssue e = only_error(parse_config("tracker:\n  model: [kf_cv\n", "f.yaml"));
  CHECK(e.origin.source == "f.yaml");
  CHECK(e.origin.line >= 2);
  CHECK(e.expected == "valid YAML");
}

TEST_CASE("nesting deeper than the YAML parser takes is named as such") {
  const std::string deep = "tracker:\n  model: " + std::string(5000, '[') + std::string(5000, ']');
  const ConfigIssue e = only_error(parse_config(deep, "n.yaml"));
  CHECK(e.origin.line == 2);
  CHECK(e.expected == "valid YAML");
  CHECK_THAT(e.got, Catch::StartsWith("nesting too deep"));
}

TEST_CASE("duplicate keys are refused") {
  const ConfigIssue e = only_error(parse_config("log:\n  level: info\n  level: debug\n", "g.yaml"));
  CHECK(e.origin.line == 3);
  CHECK(e.key == "log.level");
}

TEST_CASE("a missing file is reported") {
  const LoadResult r = load_config("/nonexistent/uavtrack.yaml");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.describe(), Catch::StartsWith("/nonexistent/uavtrack.yaml: expected a readable"));
  CHECK(check_config("/nonexistent/uavtrack.yaml") == 1);
}

TEST_CASE("overrides apply after the file with the same checks") {
  const TempFile f("tracker:\n  model: ekf_ctrv\n");
  SECTION("accepted") {
    const LoadResult r =
        load_config(f.path(), {"tracker.model=kf_cv", "track.start_position=[1, 2, 3]",
                               "track.init_mode=position", "lcm.url=memq://",
                               "tracker.ast={min_scans: 2, max_scans: 3}"});
    INFO(r.describe());
    REQUIRE(r.ok());
    CHECK(r.config.tracker.model == uavtrack::core::MotionModel::kf_cv);
    CHECK(*r.config.track.start_position == Eigen::Vector3d(1, 2, 3));
    CHECK(r.config.lcm.url == "memq://");
    CHECK(r.config.tracker.ast.min_scans == 2);
  }
  SECTION("an unknown key") {
    const ConfigIssue e = only_error(load_config(f.path(), {"tracker.modle=kf_cv"}));
    CHECK(e.origin.source == "--set tracker.modle=kf_cv");
    CHECK(e.origin.line == 0);
    CHECK(e.key == "tracker.modle");
    CHECK_THAT(e.message(),
               Catch::StartsWith("--set tracker.modle=kf_cv: tracker.modle: expected"));
  }
  SECTION("an unknown section") {
    const ConfigIssue e = only_error(load_config(f.path(), {"trackr.model=kf_cv"}));
    CHECK(e.got == "unknown key 'trackr'");
    CHECK_THAT(e.expected, Catch::Contains("sections: ") && Catch::Contains("tracker"));
  }
  SECTION("a wrong type") {
    const ConfigIssue e = only_error(load_config(f.path(), {"tracker.min_points=many"}));
    CHECK(e.key == "tracker.min_points");
    CHECK(e.expected == "an integer");
  }
  SECTION("out of range") {
    const ConfigIssue e = only_error(load_config(f.path(), {"tracker.gate_probability=1.5"}));
    CHECK(e.origin.source == "--set tracker.gate_probability=1.5");
    CHECK(e.key == "tracker.gate_probability");
    CHECK_THAT(e.expected, Catch::StartsWith("a number in [0.5, "));
  }
  SECTION("no equals sign") {
    const ConfigIssue e = only_error(load_config(f.path(), {"tracker.model"}));
    CHECK_THAT(e.expected, Catch::StartsWith("KEY=VALUE"));
  }
  SECTION("on a loaded configuration") {
    const LoadResult base = load_config(f.path());
    REQUIRE(base.ok());
    const LoadResult r = apply_overrides(base.config, {"log.level=warn"});
    REQUIRE(r.ok());
    CHECK(r.config.log_level == "warn");
    CHECK_FALSE(apply_overrides(base.config, {"log.level=loud"}).ok());
  }
}

TEST_CASE("the command-line options turn into overrides") {
  CLI::App app;
  ConfigArgs args;
  add_config_options(app, args);
  const char* argv[] = {"run",
                        "-c",
                        "x.yaml",
                        "--set",
                        "tracker.model=kf_cv",
                        "--set",
                        "lcm.url=memq://",
                        "--log-level",
                        "debug",
                        "--check-config"};
  app.parse(static_cast<int>(std::size(argv)), argv);
  CHECK(args.path == "x.yaml");
  CHECK(args.check_only);
  CHECK(overrides_of(args) ==
        std::vector<std::string>{"tracker.model=kf_cv", "lcm.url=memq://", "log.level=debug"});
  CHECK_THAT(std::string(default_config_path()), Catch::EndsWith("/uavtrack/uavtrack.yaml"));
}

TEST_CASE("to_yaml writes a configuration that reads back the same") {
  DaemonConfig c;
  c.tracker.model = uavtrack::core::MotionModel::kf_cv;
  c.track.start_position = Eigen::Vector3d(1.25, -2, 3);
  c.device.broadcast_code = "ABC123";
  c.scan.period_ns = 12'500'000;
  const LoadResult r = parse_config(to_yaml(c), "dump");
  INFO(to_yaml(c));
  INFO(r.describe());
  REQUIRE(r.ok());
  CHECK(to_yaml(r.config) == to_yaml(c));
  CHECK(r.config.scan.period_ns == 12'500'000);
}

TEST_CASE("detector yolo needs a readable model file, named with its line") {
  SECTION("a missing file") {
    const ConfigIssue e = only_error(parse_config(
        "detect:\n  detector: yolo\n  yolo:\n    model_path: /nonexistent/uav.onnx\n", "y.yaml"));
    CHECK(e.origin.line == 4);
    CHECK(
        e.message() ==
        "y.yaml:4:17: detect.yolo.model_path: expected a readable ONNX model file (detect.detector "
        "is yolo), got '/nonexistent/uav.onnx' (No such file or directory)");
  }
  SECTION("no file given") {
    const ConfigIssue e = only_error(parse_config("detect:\n  detector: yolo\n", "y.yaml"));
    CHECK(e.key == "detect.yolo.model_path");
    CHECK(e.origin.line == 1);  // the closest section the file names: detect
  }
  SECTION("a folder") {
    const ConfigIssue e = only_error(
        parse_config("detect:\n  detector: yolo\n  yolo:\n    model_path: /tmp\n", "y.yaml"));
    CHECK(e.got == "'/tmp' (not a regular file)");
  }
  SECTION("a readable file, and the YOLO settings") {
    const TempFile model("bytes; whether they are a YOLOv5 model is checked when it loads");
    const LoadResult r =
        parse_config("detect:\n  detector: yolo\n  yolo:\n    model_path: " + model.path() +
                         "\n    input_width: 1024\n    input_height: 288\n"
                         "    channels: 1\n    class_id: 2\n"
                         "    confidence: 0.6\n    iou: 0.6\n",
                     "y.yaml");
    INFO(r.describe());
    REQUIRE(r.ok());
    const auto& y = r.config.detect.yolo;
    CHECK(r.config.detect.detector == DetectorKind::yolo);
    CHECK(y.model_path == model.path());
    CHECK(y.input_width == 1024);
    CHECK(y.input_height == 288);
    CHECK(y.channels == 1);
    CHECK(y.class_id == 2);
    CHECK(y.confidence == 0.6);
    CHECK(y.iou == 0.6);
  }
  SECTION("an input size the export cannot have") {
    const ConfigIssue e =
        only_error(parse_config("detect:\n  yolo:\n    input_height: 275\n", "y.yaml"));
    CHECK(
        e.message() ==
        "y.yaml:3:19: detect.yolo.input_height: expected a multiple of 32 in [32, 4096], got 275");
  }
  SECTION("the builtin detector needs no model") {
    CHECK(parse_config("detect:\n  detector: builtin\n", "y.yaml").ok());
    CHECK(to_string(DetectorKind::yolo) == std::string("yolo"));
  }
}
