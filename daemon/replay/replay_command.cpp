#include "replay_command.hpp"

#include <cstdio>
#include <memory>

#include "command_config.hpp"
#include "daemon_config.hpp"
#include "detection_config.hpp"
#include "lcm_publishers.hpp"
#include "replay.hpp"

namespace uavtrack::replay {

namespace {
struct ReplayArgs {
  ReplayRequest request;
  std::string speed = "max";
  std::string init;
  std::string init_velocity;
  std::string source_ip;
  std::string model;  // "": the configuration's tracker.model (imm by default)
  config::CommandConfigArgs config;
  std::string lcm_url;
  bool quiet = false;
};

int run(ReplayArgs& a) {
  ReplayRequest& q = a.request;
  const auto speed = parse_speed(a.speed);
  if (!speed) {
    std::fprintf(stderr, "uavtrack replay: --speed %s: expected 'max' or a factor > 0\n",
                 a.speed.c_str());
    return 2;
  }
  q.speed = *speed;
  if (!a.init.empty()) {
    q.init = parse_xyz(a.init);
    if (!q.init) {
      std::fprintf(stderr, "uavtrack replay: --init %s: expected X,Y,Z in metres\n",
                   a.init.c_str());
      return 2;
    }
  }
  if (!a.init_velocity.empty()) {
    q.init_velocity = parse_xyz(a.init_velocity);
    if (!q.init_velocity) {
      std::fprintf(stderr, "uavtrack replay: --init-velocity %s: expected VX,VY,VZ in m/s\n",
                   a.init_velocity.c_str());
      return 2;
    }
  }
  if (!a.source_ip.empty()) {
    q.filter.source_ip = driver::parse_ipv4_host_order(a.source_ip);
    if (!q.filter.source_ip) {
      std::fprintf(stderr, "uavtrack replay: --source-ip %s: expected a dotted IPv4 address\n",
                   a.source_ip.c_str());
      return 2;
    }
  }
  std::string state_channel = "UAVTRACK_STATE";
  config::DaemonConfig file_config;
  if (a.config.given()) {
    // The daemon's configuration file: tracker, scan cut and start of the track.
    const config::LoadResult loaded = config::load_command_config(a.config);
    if (!loaded.ok()) {
      std::fprintf(stderr, "uavtrack replay: %s\n", loaded.describe().c_str());
      return 2;
    }
    q.pipeline.tracker = config::tracker_config(loaded.config);
    q.pipeline.scan = loaded.config.scan;
    if (!q.init && loaded.config.track.start_position) {
      q.init = loaded.config.track.start_position;
      q.init_velocity = loaded.config.track.start_velocity;
    }
    state_channel = loaded.config.lcm.state_channel;
    file_config = loaded.config;
  }
  // tracker.model's values; kf and ekf are the names this option had before.
  if (a.model == "kf_cv" || a.model == "kf") q.pipeline.tracker.model = core::MotionModel::kf_cv;
  if (a.model == "ekf_ctrv" || a.model == "ekf")
    q.pipeline.tracker.model = core::MotionModel::ekf_ctrv;
  if (a.model == "imm") q.pipeline.tracker.model = core::MotionModel::imm;
  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<lcm_io::LcmStatePublisher> publisher;
  if (!a.lcm_url.empty()) {
    lcm = std::make_unique<lcm::LCM>(a.lcm_url);
    if (!lcm->good()) {
      std::fprintf(stderr, "uavtrack replay: --lcm-url %s: LCM cannot open it\n",
                   a.lcm_url.c_str());
      return 2;
    }
    publisher = std::make_unique<lcm_io::LcmStatePublisher>(*lcm, state_channel);
    q.sinks.push_back(publisher.get());
  }
  if (!q.init) {
    // No start position: automatic initialisation (the configuration's detect settings).
    q.pipeline.detection = config::detection_config(file_config);
    q.pipeline.detection.enabled = true;
    if (!q.pipeline.detection.detector_error.empty()) {
      std::fprintf(stderr, "uavtrack replay: %s\n", q.pipeline.detection.detector_error.c_str());
      return 2;
    }
  }
  q.progress = !a.quiet;
  const ReplayResult r = run_replay(q);
  if (r.exit_code == 2 || !r.started) {
    std::fprintf(stderr, "uavtrack replay: %s\n", r.error.c_str());
    return r.exit_code;
  }
  std::fputs(format_summary(q, r).c_str(), stdout);
  return r.exit_code;
}
}  // namespace

void add_replay_command(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* c =
      app.add_subcommand("replay", "Replay a recording through the live decode and tracking path");
  c->add_option("file", args->request.capture,
                "Recording: pcap/pcapng capture, ROS 1 bag or Livox Viewer .lvx (told apart by "
                "content)")
      ->required();
  c->add_option("--topic", args->request.topic,
                "A bag's LiDAR topic (livox_ros_driver/CustomMsg or sensor_msgs/PointCloud2; "
                "default: the only one)");
  c->add_option("--speed", args->speed, "'max' (as fast as possible), 1 (real time) or a factor")
      ->capture_default_str();
  c->add_flag("--loop", args->request.loop, "Replay again and again (each pass a fresh track)");
  c->add_option("--init", args->init, "Start of the track: X,Y,Z in metres, sensor frame");
  c->add_option("--init-velocity", args->init_velocity, "Initial velocity VX,VY,VZ in m/s");
  c->add_option("--model", args->model,
                "Motion model, as tracker.model: kf_cv, ekf_ctrv or imm (default: the "
                "configuration's, imm)")
      ->check(CLI::IsMember({"kf_cv", "ekf_ctrv", "imm", "kf", "ekf"}));
  config::add_command_config_options(*c, args->config, "tracker, scan and track.start_position");
  c->add_option("--lcm-url", args->lcm_url,
                "Also publish each state over LCM, as the daemon does (e.g. udpm://... or "
                "file:///path/states.lcmlog?mode=w)");
  c->add_option("--data-port", args->request.filter.data_port, "UDP port of the point data")
      ->capture_default_str();
  c->add_option("--source-ip", args->source_ip, "Only datagrams from this device IP");
  c->add_option("--out", args->request.out_tum, "States as a TUM trajectory (t x y z qx qy qz qw)");
  c->add_option("--bag-out", args->request.out_bag,
                "States as a ROS 1 bag: /uavtrack/pose (geometry_msgs/PoseWithCovarianceStamped), "
                "/uavtrack/odometry (nav_msgs/Odometry), and /uavtrack/truth with --truth");
  c->add_option("--csv", args->request.out_csv,
                "States with velocity, covariance, windows and status as CSV");
  c->add_option("--truth", args->request.truth, "Ground truth (TUM) to report the RMSE against");
  c->add_flag("--quiet", args->quiet, "No progress on stderr");
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::replay
