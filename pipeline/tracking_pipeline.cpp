#include "tracking_pipeline.hpp"

#include <algorithm>
#include <chrono>

namespace uavtrack::pipeline {

std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {
class SpinGuard {
 public:
  explicit SpinGuard(std::atomic_flag& f) : f_(f) {
    while (f_.test_and_set(std::memory_order_acquire)) {
    }
  }
  ~SpinGuard() { f_.clear(std::memory_order_release); }

 private:
  std::atomic_flag& f_;
};
}  // namespace

TrackingPipeline::TrackingPipeline(const PipelineConfig& config, std::vector<StateSink*> sinks)
    : c_(config),
      sinks_(std::move(sinks)),
      tracker_(config.tracker),
      assembler_(config.scan),
      ring_(config.ring_blocks),
      commands_(64),
      wake_backlog_(std::max<std::size_t>(1, config.ring_blocks / 8)),
      detection_(std::make_unique<DetectionStage>(config.detection)),
      auto_init_(config.detection.enabled) {
  // One static scene: the tracker learns it, the detector reads it.
  detection_->use_static_scene(&tracker_.scene());
}

TrackingPipeline::~TrackingPipeline() { stop(); }

void TrackingPipeline::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { tracker_loop(); });
}

void TrackingPipeline::push_datagram(std::span<const std::uint8_t> payload,
                                     std::int64_t arrival_ns) {
  const bool ok = decoder_.decode(payload, staging_);
  {
    SpinGuard g(snapshot_lock_);
    decoder_shared_ = decoder_.counters();
  }
  if (!ok) return;
  staging_.arrival_ns = arrival_ns;
  queue_staging();
}

void TrackingPipeline::push_points(std::span<const core::Point> points, std::int64_t arrival_ns) {
  for (std::size_t at = 0; at < points.size(); at += staging_.points.size()) {
    const std::size_t n = std::min(staging_.points.size(), points.size() - at);
    std::copy_n(points.begin() + static_cast<std::ptrdiff_t>(at), n, staging_.points.begin());
    staging_.count = static_cast<std::uint32_t>(n);
    staging_.arrival_ns = arrival_ns;
    queue_staging();
  }
}

void TrackingPipeline::queue_staging() {
  while (!ring_.push(staging_)) {
    if (!c_.wait_when_full || stopping_.load()) {
      ring_drops_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // replay: let the tracker drain
  }
  const auto waiting = static_cast<std::uint64_t>(ring_.read_available());
  if (waiting > ring_high_water_.load(std::memory_order_relaxed))
    ring_high_water_.store(waiting, std::memory_order_relaxed);
  // The tracker thread is woken only when this block may close a scan (its last point lies in a
  // later period than the previous block's) or when the ring fills up: about once per scan instead
  // of once per datagram. The blocks in between wait in the ring; nothing else needs them sooner.
  if (staging_.count == 0) return;
  last_pushed_t_ns_ = staging_.points[staging_.count - 1].t_ns;
  const std::int64_t period = last_pushed_t_ns_ / c_.scan.period_ns;
  if (period != last_pushed_period_ || waiting >= wake_backlog_) wake();
  last_pushed_period_ = period;
}

bool TrackingPipeline::command_start(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                     TrackOrigin origin) {
  const bool queued = commands_.push(Command{Command::Kind::start, p, v, origin});
  wake();
  return queued;
}

bool TrackingPipeline::command_reset() {
  const bool queued = commands_.push(
      Command{Command::Kind::reset, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  wake();
  return queued;
}

void TrackingPipeline::run_commands() {
  Command cmd;
  while (commands_.pop(cmd)) {
    // A command wins over the run in flight (and the tracker's scene is written from here on).
    if (worker_ && worker_->in_flight()) collect_detection(nullptr, false);
    if (cmd.kind == Command::Kind::start) {
      if (tracker_.start(cmd.p, cmd.v)) {
        origin_ = cmd.origin;
        started_t_ns_ = last_scan_t_ns_;
      }
    } else {
      tracker_.reset();
    }
  }
}

void TrackingPipeline::emit(const core::ScanView& scan) {
  PublishedState s;
  s.state = tracker_.step(scan);
  if (s.state.scan_rejected) return;
  last_scan_t_ns_ = scan.t_ns;
  // Automatic initialisation: the detector runs on this scan stream while no track runs.
  const core::TrackStatus st = s.state.status;
  const bool no_track =
      st == core::TrackStatus::waiting || (st == core::TrackStatus::lost && c_.detection.reacquire);
  detect_on(scan, no_track && auto_init_.load(std::memory_order_relaxed));
  s.origin = origin_;
  s.started_t_ns = started_t_ns_;
  s.sequence = ++sequence_;
  s.latency_ns = current_arrival_ns_ > 0 ? monotonic_ns() - current_arrival_ns_ : -1;
  for (StateSink* sink : sinks_) sink->on_state(s);
  SpinGuard g(snapshot_lock_);
  shared_.states = sequence_;
  shared_.status = s.state.status;
  shared_.scans = assembler_.counters();
  shared_.tracker = tracker_.counters();
  shared_.track_origin = origin_;
  shared_.track_started_t_ns = started_t_ns_;
  shared_.detection = detection_counters_;
}

void TrackingPipeline::detect_on(const core::ScanView& scan, bool run) {
  const int handoff = std::min(c_.detection.handoff_scans, c_.detection.every_scans - 1);
  if (worker_ && worker_->in_flight() && ++scans_in_flight_ >= handoff)
    collect_detection(&scan, run);
  if (!detection_->keep(scan, run)) return;
  if (handoff == 0) {
    const auto d = detection_->detect(scan.t_ns);
    detection_counters_ = detection_->counters();
    if (d) start_detected(*d, scan.t_ns);
    return;
  }
  // The worker reads the scene and the scans kept: neither changes until the answer is taken.
  if (!worker_) worker_ = std::make_unique<DetectionWorker>(*detection_);
  tracker_.hold_scene_learning();
  detection_->hold(true);
  scans_in_flight_ = 0;
  launched_t_ns_ = scan.t_ns;
  worker_->launch(scan.t_ns);
}

void TrackingPipeline::collect_detection(const core::ScanView* scan, bool start) {
  const auto d = worker_->collect();
  detection_->hold(false);
  tracker_.release_scene_learning();
  detection_counters_ = detection_->counters();
  if (d && start && scan != nullptr) {
    // The run looked at the scan of launched_t_ns_: move the start on to this one.
    detect::Detection moved = *d;
    moved.position += d->velocity * core::to_seconds(scan->t_ns - launched_t_ns_);
    start_detected(moved, scan->t_ns);
  }
}

void TrackingPipeline::start_detected(const detect::Detection& d, core::TimeNs t_ns) {
  if (tracker_.start(d.position, d.velocity)) {
    origin_ = TrackOrigin::detect;
    started_t_ns_ = t_ns;
  }
}

void TrackingPipeline::process(const PointBlock& b) {
  current_arrival_ns_ = b.arrival_ns;
  assembler_.add(std::span<const core::Point>(b.points.data(), b.count),
                 [this](const core::ScanView& s) { emit(s); });
}

void TrackingPipeline::wake() {
  // Only a sleeping tracker thread needs the futex wake; a busy one sees the ring (Dekker pattern:
  // the fences order our push before the load of `sleeping_`, and its store before its ring check).
  std::atomic_thread_fence(std::memory_order_seq_cst);
  if (!sleeping_.load(std::memory_order_relaxed)) return;
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_one();
}

void TrackingPipeline::wake_always() {
  signal_.fetch_add(1, std::memory_order_release);
  signal_.notify_one();
}

void TrackingPipeline::tracker_loop() {
  for (;;) {
    const std::uint32_t seen = signal_.load(std::memory_order_acquire);
    if (stopping_.load()) return;
    run_commands();
    bool worked = false;
    // Blocks are processed in place in the ring, not copied out.
    while (ring_.consume_one([this](const PointBlock& b) {
      run_commands();
      process(b);
    })) {
      worked = true;
    }
    if (finishing_.load() && ring_.read_available() == 0) {
      run_commands();
      assembler_.flush([this](const core::ScanView& s) { emit(s); });
      if (worker_ && worker_->in_flight()) collect_detection(nullptr, false);
      SpinGuard g(snapshot_lock_);
      shared_.scans = assembler_.counters();
      return;
    }
    // Sleep until the next push, command or stop; a push after `seen` was read wakes at once.
    if (!worked) {
      sleeping_.store(true, std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_seq_cst);
      if (ring_.read_available() == 0 && commands_.read_available() == 0 && !finishing_.load() &&
          !stopping_.load())
        signal_.wait(seen, std::memory_order_acquire);
      sleeping_.store(false, std::memory_order_relaxed);
    }
  }
}

void TrackingPipeline::finish() {
  if (!thread_.joinable()) return;
  finishing_.store(true);
  wake_always();
  thread_.join();
}

void TrackingPipeline::stop() {
  if (!thread_.joinable()) return;
  stopping_.store(true);
  wake_always();
  thread_.join();
}

PipelineCounters TrackingPipeline::counters() const {
  SpinGuard g(snapshot_lock_);
  PipelineCounters c = shared_;
  c.decoder = decoder_shared_;
  c.ring_drops = ring_drops_.load();
  c.ring_high_water = ring_high_water_.load();
  return c;
}

}  // namespace uavtrack::pipeline
