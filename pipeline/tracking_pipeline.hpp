#pragma once
// The path every datagram takes, live or replayed: decode into a point block on the ingest
// thread, a lock-free single-producer single-consumer ring, and on the tracker thread scan
// assembly by sensor time, the dual tracker and the state sinks.

#include <Eigen/Core>
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <memory>
#include <span>
#include <thread>
#include <vector>

#include "block_ring.hpp"
#include "datagram_decoder.hpp"
#include "detection_stage.hpp"
#include "detection_worker.hpp"
#include "state_sink.hpp"
#include "track_origin.hpp"
#include "uavtrack/core/dual_tracker.hpp"
#include "uavtrack/core/scan_assembler.hpp"

namespace uavtrack::pipeline {

struct PipelineConfig {
  core::DualTrackerConfig tracker;
  core::ScanAssemblerConfig scan;
  std::size_t ring_blocks = 4096;  // about 1.6 s of Horizon packets
  // Replay waits for room in the ring (same answer at any speed); live counts a full ring as
  // drops and never blocks the socket.
  bool wait_when_full = false;
  DetectionStageConfig detection;  // automatic initialisation (off by default)
};

struct PipelineCounters {
  DecoderCounters decoder;            // ingest thread's view, copied at snapshot
  std::uint64_t ring_drops = 0;       // blocks dropped on a full ring (live only)
  std::uint64_t ring_high_water = 0;  // most blocks waiting at once
  std::uint64_t states = 0;
  core::ScanAssemblerCounters scans;
  core::TrackerCounters tracker;
  core::TrackStatus status = core::TrackStatus::waiting;
  TrackOrigin track_origin = TrackOrigin::none;  // what started the current (or last) track
  core::TimeNs track_started_t_ns = 0;           // sensor time of that start
  DetectionCounters detection;
};

class TrackingPipeline {
 public:
  TrackingPipeline(const PipelineConfig& config, std::vector<StateSink*> sinks);
  ~TrackingPipeline();

  // Starts the tracker thread.
  void start();
  // Ingest thread: decodes one data datagram and queues its points. arrival_ns: monotonic host
  // time of reception (0 when replaying).
  void push_datagram(std::span<const std::uint8_t> payload, std::int64_t arrival_ns);
  // Ingest thread: points decoded elsewhere (a recording's messages), with their sensor times;
  // queued in blocks like a datagram's points.
  void push_points(std::span<const core::Point> points, std::int64_t arrival_ns);
  // Ingest thread: sensor time of the newest point queued (0: none yet), and the scan period: the
  // block that closes the newest point's scan is the first with a point in the next period.
  std::int64_t newest_pushed_t_ns() const { return last_pushed_t_ns_; }
  std::int64_t scan_period_ns() const { return c_.scan.period_ns; }
  // Any thread: start the track at p (with velocity v), or drop it. False when the command queue
  // was full and the command was dropped.
  bool command_start(const Eigen::Vector3d& p, const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                     TrackOrigin origin = TrackOrigin::command);
  // Any thread: switch automatic initialisation on or off (live: init_mode commands).
  void set_auto_init(bool on) { auto_init_.store(on); }
  bool command_reset();
  // Processes everything queued, emits the last open scan and stops the tracker thread.
  void finish();
  // Stops the tracker thread now (queued blocks are dropped).
  void stop();

  PipelineCounters counters() const;

 private:
  struct Command {
    enum class Kind { start, reset } kind;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    TrackOrigin origin = TrackOrigin::command;
  };
  void tracker_loop();
  void queue_staging();
  void wake();
  void wake_always();
  void process(const PointBlock& b);
  void run_commands();
  void emit(const core::ScanView& scan);
  void detect_on(const core::ScanView& scan, bool run);
  // Takes the answer of the run in flight; start: a detection may start the track.
  void collect_detection(const core::ScanView* scan, bool start);
  void start_detected(const detect::Detection& d, core::TimeNs t_ns);

  PipelineConfig c_;
  std::vector<StateSink*> sinks_;
  core::DualTracker tracker_;
  core::ScanAssembler assembler_;
  DatagramDecoder decoder_;  // ingest thread only
  BlockRing ring_;
  boost::lockfree::spsc_queue<Command> commands_;
  std::atomic<std::uint32_t> signal_{0};  // bumped to wake the tracker thread
  std::atomic<bool> sleeping_{false};     // the tracker thread waits on signal_
  std::atomic<bool> finishing_{false};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  PointBlock staging_;                   // ingest thread: decode target
  std::int64_t last_pushed_period_ = 0;  // ingest thread: scan period of the last block's end
  std::int64_t last_pushed_t_ns_ = 0;    // ingest thread: sensor time of the last block's end
  std::size_t wake_backlog_;             // this many waiting blocks wake the tracker regardless

  std::unique_ptr<DetectionStage> detection_;
  std::unique_ptr<DetectionWorker> worker_;  // made at the first run handed off
  int scans_in_flight_ = 0;                  // scans since the run in flight was launched
  core::TimeNs launched_t_ns_ = 0;
  DetectionCounters detection_counters_;  // the stage's, copied when no run is in flight
  std::atomic<bool> auto_init_{false};
  TrackOrigin origin_ = TrackOrigin::none;
  core::TimeNs started_t_ns_ = 0;
  core::TimeNs last_scan_t_ns_ = 0;

  std::int64_t current_arrival_ns_ = 0;
  std::uint64_t sequence_ = 0;

  // Written by one thread, read by snapshots.
  std::atomic<std::uint64_t> ring_drops_{0};
  std::atomic<std::uint64_t> ring_high_water_{0};
  mutable std::atomic_flag snapshot_lock_ = ATOMIC_FLAG_INIT;
  PipelineCounters shared_;  // tracker-thread counters, published under snapshot_lock_
  DecoderCounters decoder_shared_;
};

std::int64_t monotonic_ns();

}  // namespace uavtrack::pipeline
