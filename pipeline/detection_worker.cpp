#include "detection_worker.hpp"

#include <pthread.h>
#include <sched.h>

namespace uavtrack::pipeline {

namespace {
bool set_policy(pthread_t thread, int policy) {
  sched_param p{};
  return ::pthread_setschedparam(thread, policy, &p) == 0;
}
}  // namespace

DetectionWorker::DetectionWorker(DetectionStage& stage)
    : stage_(stage), thread_([this] { loop(); }) {}

DetectionWorker::~DetectionWorker() {
  {
    std::lock_guard lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void DetectionWorker::launch(core::TimeNs t_ns) {
  {
    std::lock_guard lock(m_);
    job_ = true;
    done_ = false;
    lifted_ = false;
    t_ns_ = t_ns;
  }
  in_flight_ = true;
  cv_.notify_all();
}

std::optional<detect::Detection> DetectionWorker::collect() {
  std::unique_lock lock(m_);
  if (!done_) {
    // The tracker thread waits for it now: on a loaded machine an idle-class thread may not run at
    // all. Raising it back needs root or RLIMIT_NICE (LimitNICE= of the unit); without, it stays.
    // Under the lock, as the worker's own lowering: whichever comes second wins, and it is this.
    lifted_ = true;
    set_policy(thread_.native_handle(), SCHED_OTHER);
    cv_.wait(lock, [this] { return done_; });
  }
  done_ = false;
  in_flight_ = false;
  return std::move(answer_);
}

void DetectionWorker::loop() {
  std::unique_lock lock(m_);
  for (;;) {
    cv_.wait(lock, [this] { return job_ || quit_; });
    if (quit_) return;
    job_ = false;
    const core::TimeNs t = t_ns_;
    // Below every other thread (SCHED_IDLE): on a busy core the tracker and the ingest threads run
    // first, so that their states go out on time; collect() lifts it when it has to wait (maybe
    // before this run began: then it stays lifted).
    if (!lifted_) set_policy(::pthread_self(), SCHED_IDLE);
    lock.unlock();
    std::optional<detect::Detection> d;
    try {
      d = stage_.detect(t);
    } catch (...) {  // a detector that throws (allocation, OpenCV) finds nothing this run
      d.reset();
    }
    lock.lock();
    answer_ = std::move(d);
    done_ = true;
    cv_.notify_all();
  }
}

}  // namespace uavtrack::pipeline
