#include "pipeline_bench.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <uavtrack/track_state_t.hpp>
#include <vector>

#include "daemon_config.hpp"
#include "detection_config.hpp"
#include "lcm_publishers.hpp"
#include "live_ingest.hpp"
#include "live_pipeline_config.hpp"
#include "uavtrack/driver/emulator/demo_scene.hpp"
#include "uavtrack/driver/emulator/emulator.hpp"

namespace uavtrack::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kStateChannel = "UAVTRACK_STATE";

driver::emulator::DemoSceneConfig scene_config() {
  driver::emulator::DemoSceneConfig c;
  c.target_radius_m = 0.2;  // UAV-sized
  return c;
}

// ---- The emulator, in a child process forked before this process starts any thread.

struct EmulatorRequest {
  std::uint16_t broadcast_port = 0;
  double rate_scale = 1.0;
};
struct EmulatorReport {
  std::uint64_t point_packets = 0;
  std::uint64_t skipped = 0;
};

bool read_exact(int fd, void* p, std::size_t n) {
  auto* b = static_cast<char*>(p);
  while (n > 0) {
    const ssize_t r = ::read(fd, b, n);
    if (r <= 0) return false;
    b += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

[[noreturn]] void emulator_main(int requests, int reports) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  sigset_t term;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, nullptr);  // taken by sigwait below; the emulator's thread too
  EmulatorRequest q;
  if (!read_exact(requests, &q, sizeof q)) ::_exit(0);
  EmulatorReport report;
  try {
    driver::emulator::EmulatorConfig ec;
    ec.broadcast_to = {{127, 0, 0, 1}, q.broadcast_port};
    ec.broadcast_interval = driver::Millis(100);
    ec.point_rate_scale = q.rate_scale;
    driver::emulator::EmulatorNetConfig net;
    net.device_ip = "127.0.0.2";
    net.cmd_port = 0;
    auto feed = std::make_shared<driver::emulator::PointPacketFeed>(
        std::make_shared<driver::emulator::DemoScene>(scene_config()));
    driver::emulator::Emulator emulator(ec, feed, net);
    emulator.start();
    int sig = 0;
    sigwait(&term, &sig);
    emulator.stop();
    const auto s = emulator.snapshot();
    report = {s.stats.point_packets, s.stats.skipped_packets};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emulator: %s\n", e.what());
  }
  (void)::write(reports, &report, sizeof report);
  ::_exit(0);
}

class EmulatorChild {
 public:
  EmulatorChild() {
    int a[2];
    int b[2];
    if (::pipe(a) != 0 || ::pipe(b) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) emulator_main(a[0], b[1]);
    ::close(a[0]);
    ::close(b[1]);
    requests_ = a[1];
    reports_ = b[0];
  }
  ~EmulatorChild() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (requests_ >= 0) ::close(requests_);
    if (reports_ >= 0) ::close(reports_);
  }
  EmulatorChild(const EmulatorChild&) = delete;
  EmulatorChild& operator=(const EmulatorChild&) = delete;

  bool ok() const { return pid_ > 0 && requests_ >= 0; }
  bool start(std::uint16_t broadcast_port, double rate_scale) {
    const EmulatorRequest q{broadcast_port, rate_scale};
    return ::write(requests_, &q, sizeof q) == static_cast<ssize_t>(sizeof q);
  }
  EmulatorReport stop() {
    EmulatorReport r;
    ::kill(pid_, SIGTERM);
    if (!read_exact(reports_, &r, sizeof r)) r = {};
    ::waitpid(pid_, nullptr, 0);
    reaped_ = true;
    return r;
  }

 private:
  pid_t pid_ = -1;
  int requests_ = -1;
  int reports_ = -1;
  bool reaped_ = false;
};

// ---- The daemon side.

// Starts the track on the demo target when there is none (tracker thread: the only producer of
// commands here).
class TrackStarter final : public pipeline::StateSink {
 public:
  explicit TrackStarter(driver::emulator::DemoScene scene) : scene_(scene) {}
  pipeline::TrackingPipeline* pipe = nullptr;
  void on_state(const pipeline::PublishedState& s) override {
    const bool none =
        s.state.status == core::TrackStatus::waiting || s.state.status == core::TrackStatus::lost;
    if (!none) {
      asked_ = false;
      return;
    }
    if (asked_ || pipe == nullptr) return;
    const core::TimeNs t = s.state.t_ns + 10'000'000;  // the next scan
    Eigen::Vector3d p;
    Eigen::Vector3d p2;
    scene_.target_at(t, p.x(), p.y(), p.z());
    scene_.target_at(t + 10'000'000, p2.x(), p2.y(), p2.z());
    pipe->command_start(p, (p2 - p) / 0.01);
    asked_ = true;
  }

 private:
  driver::emulator::DemoScene scene_;
  bool asked_ = false;
};

// Searching: drops every track the detector starts, so that it goes on searching.
class TrackDropper final : public pipeline::StateSink {
 public:
  pipeline::TrackingPipeline* pipe = nullptr;
  void on_state(const pipeline::PublishedState& s) override {
    const bool none =
        s.state.status == core::TrackStatus::waiting || s.state.status == core::TrackStatus::lost;
    if (!none && pipe != nullptr) pipe->command_reset();
  }
};

// The states as a subscriber sees them, on a thread of its own whose CPU is not the daemon's.
class StateSubscriber {
 public:
  StateSubscriber(lcm::LCM& lcm, std::size_t expected) : lcm_(lcm) {
    latency_ns_.reserve(expected);
    tracking_.reserve(expected);
    auto* sub = lcm_.subscribe(kStateChannel, &StateSubscriber::on_state, this);
    sub->setQueueCapacity(100000);
    thread_ = std::thread([this] {
      while (!stopping_.load()) lcm_.handleTimeout(20);
    });
  }
  ~StateSubscriber() { stop(); }
  void stop() {
    stopping_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::size_t received() const {
    const std::lock_guard lock(mutex_);
    return latency_ns_.size();
  }
  double cpu_seconds() {
    clockid_t id;
    timespec ts{};
    if (pthread_getcpuclockid(thread_.native_handle(), &id) != 0 || clock_gettime(id, &ts) != 0)
      return 0.0;
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  // Latencies of states [from, to), also of those without a track, and how many were tracking.
  void window(std::size_t from, std::size_t to, std::vector<std::int64_t>& latency,
              std::vector<std::int64_t>& untracked_latency, std::uint64_t& tracking) const {
    const std::lock_guard lock(mutex_);
    to = std::min(to, latency_ns_.size());
    tracking = 0;
    for (std::size_t i = from; i < to; ++i) {
      if (latency_ns_[i] >= 0) latency.push_back(latency_ns_[i]);
      if (latency_ns_[i] >= 0 && !tracking_[i]) untracked_latency.push_back(latency_ns_[i]);
      tracking += tracking_[i] ? 1 : 0;
    }
  }

 private:
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const track_state_t* m) {
    const std::lock_guard lock(mutex_);
    latency_ns_.push_back(m->latency_ns);
    tracking_.push_back(m->status == track_state_t::STATUS_TRACKING);
  }
  lcm::LCM& lcm_;
  mutable std::mutex mutex_;
  std::vector<std::int64_t> latency_ns_;
  std::vector<bool> tracking_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

double current_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0.0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0.0;
}

// Drops of the IPv4 UDP socket bound to 127.0.0.1:port (last column of /proc/net/udp); -1 when
// not found.
std::int64_t socket_drops(std::uint16_t port) {
  std::ifstream in("/proc/net/udp");
  char local[32];
  std::snprintf(local, sizeof local, "0100007F:%04X", static_cast<unsigned>(port));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string slot;
    std::string address;
    f >> slot >> address;
    if (address != local) continue;
    std::string field;
    std::string last;
    while (f >> field) last = field;
    try {
      return std::stoll(last);
    } catch (...) {
      return -1;
    }
  }
  return -1;
}

double percentile_ms(const std::vector<std::int64_t>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto i =
      std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())));
  return 1e-6 * static_cast<double>(sorted[i]);
}

PipelinePhaseResult run_phase(EmulatorChild& emulator, double seconds, double rate_scale,
                              const PipelineBenchOptions& options, std::string& error) {
  const std::string& url = options.lcm_url;
  PipelinePhaseResult r;
  r.seconds = seconds;
  r.rate_scale = rate_scale;
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    error = "LCM: cannot open " + url;
    return r;
  }
  const config::DaemonConfig defaults;
  lcm_io::LcmStatePublisher publisher(lcm, kStateChannel);
  TrackStarter starter{driver::emulator::DemoScene(scene_config())};
  TrackDropper dropper;
  pipeline::PipelineConfig pc = config::live_pipeline_config(defaults);
  if (options.searching) {
    pc.detection = config::detection_config(defaults);
    pc.detection.enabled = true;
    if (options.handoff_scans >= 0) pc.detection.handoff_scans = options.handoff_scans;
  }
  pipeline::StateSink* control = options.searching ? static_cast<pipeline::StateSink*>(&dropper)
                                                   : static_cast<pipeline::StateSink*>(&starter);
  pipeline::TrackingPipeline pipe(pc, {&publisher, control});
  starter.pipe = &pipe;
  dropper.pipe = &pipe;
  driver::DeviceSessionConfig sc;
  sc.broadcast_bind = sc.host_bind = "127.0.0.1";
  sc.broadcast_port = sc.cmd_port = sc.data_port = 0;
  sc.session.device_cmd_port = 0;  // the emulator's ephemeral port, from its broadcast
  sc.receive_buffer_bytes = defaults.device.receive_buffer_bytes;
  const auto scans = static_cast<std::size_t>((seconds + 3.0) * 100.0 * rate_scale);
  StateSubscriber subscriber(lcm, scans);
  live::LiveIngest ingest(sc, &pipe, nullptr);
  pipe.start();
  ingest.start();
  if (!emulator.start(ingest.broadcast_port(), rate_scale)) {
    error = "emulator: not started";
    return r;
  }
  const auto give_up = Clock::now() + std::chrono::seconds(5);
  while (ingest.snapshot().state != driver::SessionState::streaming || subscriber.received() == 0) {
    if (Clock::now() > give_up) {
      error = "the emulated device did not stream within 5 s";
      emulator.stop();
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));  // warm-up: windows fill

  const auto c0 = pipe.counters();
  const std::size_t s0 = subscriber.received();
  const double cpu0 = process_cpu_seconds() - subscriber.cpu_seconds();
  const std::int64_t drops0 = socket_drops(ingest.data_port());
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const auto c1 = pipe.counters();
  const std::size_t s1 = subscriber.received();
  const double cpu1 = process_cpu_seconds() - subscriber.cpu_seconds();
  const std::int64_t drops1 = socket_drops(ingest.data_port());
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const EmulatorReport sent = emulator.stop();
  ingest.stop();
  pipe.stop();
  subscriber.stop();

  std::vector<std::int64_t> latency;
  std::vector<std::int64_t> untracked;
  latency.reserve(s1 - s0);
  subscriber.window(s0, s1, latency, untracked, r.tracking_states);
  std::sort(latency.begin(), latency.end());
  std::sort(untracked.begin(), untracked.end());
  r.untracked_latency_p99_ms = percentile_ms(untracked, 0.99);
  r.untracked_latency_max_ms =
      untracked.empty() ? 0.0 : 1e-6 * static_cast<double>(untracked.back());
  r.states = s1 - s0;
  r.latency_p50_ms = percentile_ms(latency, 0.5);
  r.latency_p99_ms = percentile_ms(latency, 0.99);
  r.latency_max_ms = latency.empty() ? 0.0 : 1e-6 * static_cast<double>(latency.back());
  r.packets = c1.decoder.packets - c0.decoder.packets;
  r.packets_per_s = static_cast<double>(r.packets) / wall;
  r.cpu_percent = 100.0 * (cpu1 - cpu0) / wall;
  r.ring_drops = c1.ring_drops - c0.ring_drops;
  r.socket_drops = drops0 >= 0 && drops1 >= 0 ? drops1 - drops0 : -1;
  r.decoder_rejects = c1.decoder.rejected - c0.decoder.rejected;
  r.lost_packets = c1.decoder.lost_packets_estimate - c0.decoder.lost_packets_estimate;
  r.emulator_skipped = sent.skipped;
  r.queue_high_water = c1.ring_high_water;
  r.detection_runs = c1.detection.runs - c0.detection.runs;
  return r;
}

void phase_json(std::ostringstream& o, const PipelinePhaseResult& p) {
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "{\"seconds\": %.1f, \"rate_scale\": %.1f, \"packets\": %llu, \"packets_per_s\": "
      "%.0f, \"states\": %llu, \"tracking_states\": %llu, \"latency_p50_ms\": %.3f, "
      "\"latency_p99_ms\": %.3f, \"latency_max_ms\": %.3f, \"cpu_percent\": %.2f, "
      "\"ring_drops\": %llu, \"socket_drops\": %lld, \"decoder_rejects\": %llu, "
      "\"lost_packets\": %llu, \"emulator_skipped\": %llu, \"queue_high_water\": %llu, "
      "\"detection_runs\": %llu, \"untracked_latency_p99_ms\": %.3f, "
      "\"untracked_latency_max_ms\": %.3f}",
      p.seconds, p.rate_scale, static_cast<unsigned long long>(p.packets), p.packets_per_s,
      static_cast<unsigned long long>(p.states), static_cast<unsigned long long>(p.tracking_states),
      p.latency_p50_ms, p.latency_p99_ms, p.latency_max_ms, p.cpu_percent,
      static_cast<unsigned long long>(p.ring_drops), static_cast<long long>(p.socket_drops),
      static_cast<unsigned long long>(p.decoder_rejects),
      static_cast<unsigned long long>(p.lost_packets),
      static_cast<unsigned long long>(p.emulator_skipped),
      static_cast<unsigned long long>(p.queue_high_water),
      static_cast<unsigned long long>(p.detection_runs), p.untracked_latency_p99_ms,
      p.untracked_latency_max_ms);
  o << buf;
}

}  // namespace

PipelineBenchResult run_pipeline_bench(const PipelineBenchOptions& options) {
  PipelineBenchResult r;
  r.lcm_url = options.lcm_url;
  r.rss_mb_before = current_rss_mb();
  // Both children now, while this process has one thread.
  EmulatorChild nominal_emulator;
  EmulatorChild soak_emulator;
  if (!nominal_emulator.ok() || !soak_emulator.ok()) {
    r.error = "cannot fork the emulator";
    return r;
  }
  r.searching = options.searching;
  r.handoff_scans = options.handoff_scans >= 0
                        ? options.handoff_scans
                        : config::detection_config(config::DaemonConfig{}).handoff_scans;
  r.nominal = run_phase(nominal_emulator, options.seconds, 1.0, options, r.error);
  r.peak_rss_mb_nominal = peak_rss_mb();
  if (!r.error.empty()) return r;
  r.soak =
      run_phase(soak_emulator, options.soak_seconds, options.soak_rate_scale, options, r.error);
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

std::string to_json(const PipelineBenchResult& r) {
  std::ostringstream o;
  o << "{\"lcm_url\": \"" << r.lcm_url << "\", \"cpu_method\": \"" << kPipelineCpuMethod
    << "\", \"searching\": " << (r.searching ? "true" : "false")
    << ", \"handoff_scans\": " << r.handoff_scans << ", \"rss_mb_before\": " << r.rss_mb_before
    << ", \"peak_rss_mb_nominal\": " << r.peak_rss_mb_nominal
    << ", \"peak_rss_mb\": " << r.peak_rss_mb << ", \"nominal\": ";
  phase_json(o, r.nominal);
  o << ", \"soak\": ";
  phase_json(o, r.soak);
  o << "}";
  return o.str();
}

namespace {
std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}
}  // namespace

std::string to_text(const PipelineBenchResult& r) {
  char buf[4096];
  const PipelinePhaseResult& n = r.nominal;
  const PipelinePhaseResult& s = r.soak;
  const auto socket = [](std::int64_t d) {
    return d < 0 ? std::string("not measurable") : std::to_string(d);
  };
  std::snprintf(
      buf, sizeof buf,
      "live path: emulated Horizon (child process, demo target) -> DeviceSession -> LiveIngest -> "
      "TrackingPipeline -> LCM state publisher on %s\n"
      "nominal rate, %.1f s: %llu packets (%.0f/s), %llu states over LCM (%llu tracking)\n"
      "  latency, scan's last datagram to LCM state: p50 %.3f ms (target <= 0.5), p99 %.3f ms "
      "(target <= 2), max %.3f ms\n"
      "  CPU, daemon side: %.2f%% of one core (target <= 5%%) [%s]\n"
      "  peak RSS, daemon side: %.1f MB (target <= 64 MB; %.1f MB before the pipeline was built)\n"
      "  drops: ring %llu, socket %s, decoder rejects %llu, lost (timestamp gaps) %llu\n"
      "soak at %.0fx the packet rate, %.1f s: %llu packets (%.0f/s), %llu states (%llu tracking), "
      "queue high water %llu blocks\n"
      "  drops (target: zero): ring %llu, socket %s, decoder rejects %llu, lost (timestamp gaps) "
      "%llu; emulator behind (packets not sent) %llu\n"
      "  CPU %.2f%% of one core, peak RSS %.1f MB\n",
      r.lcm_url.c_str(), n.seconds, static_cast<unsigned long long>(n.packets), n.packets_per_s,
      static_cast<unsigned long long>(n.states), static_cast<unsigned long long>(n.tracking_states),
      n.latency_p50_ms, n.latency_p99_ms, n.latency_max_ms, n.cpu_percent, kPipelineCpuMethod,
      r.peak_rss_mb_nominal, r.rss_mb_before, static_cast<unsigned long long>(n.ring_drops),
      socket(n.socket_drops).c_str(), static_cast<unsigned long long>(n.decoder_rejects),
      static_cast<unsigned long long>(n.lost_packets), s.rate_scale, s.seconds,
      static_cast<unsigned long long>(s.packets), s.packets_per_s,
      static_cast<unsigned long long>(s.states), static_cast<unsigned long long>(s.tracking_states),
      static_cast<unsigned long long>(s.queue_high_water),
      static_cast<unsigned long long>(s.ring_drops), socket(s.socket_drops).c_str(),
      static_cast<unsigned long long>(s.decoder_rejects),
      static_cast<unsigned long long>(s.lost_packets),
      static_cast<unsigned long long>(s.emulator_skipped), s.cpu_percent, r.peak_rss_mb);
  std::string mode = "mode: tracking (a track is started on the demo target)\n";
  if (r.searching)
    mode = "mode: searching (init_mode detect, every track dropped again; detect.handoff_scans " +
           std::to_string(r.handoff_scans) + "): " + std::to_string(n.detection_runs) +
           " detection runs at the nominal rate, " + std::to_string(s.detection_runs) +
           " in the soak; latency of the states without a track: p99 " +
           fixed3(n.untracked_latency_p99_ms) + " ms, max " + fixed3(n.untracked_latency_max_ms) +
           " ms (a state with a track is the scan a detection started it on)\n";
  return mode + buf;
}

}  // namespace uavtrack::bench
