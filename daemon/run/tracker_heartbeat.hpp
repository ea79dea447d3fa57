#pragma once
// The tracker thread's heartbeat for systemd's watchdog, and the latest track status. Without a
// track (lost, or waiting after a reset) it asks `restart` once to start one again (init_mode
// position); restart returns whether it did.

#include <atomic>
#include <chrono>
#include <functional>

#include "state_sink.hpp"
#include "systemd_notify.hpp"

namespace uavtrack::run {

class TrackerHeartbeat final : public pipeline::StateSink {
 public:
  explicit TrackerHeartbeat(service::SystemdNotifier& n) : notifier_(n) {}
  void on_state(const pipeline::PublishedState& s) override {
    notifier_.watchdog_if_due(std::chrono::steady_clock::now());
    status_.store(s.state.status, std::memory_order_relaxed);
    const bool no_track =
        s.state.status == core::TrackStatus::lost || s.state.status == core::TrackStatus::waiting;
    if (!no_track) {
      restart_asked_ = false;
    } else if (!restart_asked_ && restart) {
      restart_asked_ = restart();
    }
  }
  core::TrackStatus status() const { return status_.load(std::memory_order_relaxed); }

  std::function<bool()> restart;  // set before the pipeline starts; runs on the tracker thread

 private:
  service::SystemdNotifier& notifier_;
  std::atomic<core::TrackStatus> status_{core::TrackStatus::waiting};
  bool restart_asked_ = false;
};

}  // namespace uavtrack::run
