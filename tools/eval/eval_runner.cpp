#include "eval_runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "eval_methods.hpp"
#include "eval_progress.hpp"
#include "replay.hpp"

namespace uavtrack::eval {

namespace {

// Keeps the positions of the states that carry an estimate, as the replay's own evaluation does.
class EstimateCollector final : public pipeline::StateSink {
 public:
  void on_state(const pipeline::PublishedState& s) override {
    if (s.state.has_estimate) estimates.push_back({s.state.t_ns, s.state.position});
  }
  std::vector<core::TimedPosition> estimates;
};

// The positions of the states that claim a measurement (status tracking), to count the time a
// track was measured on something that is not the UAV.
class TrackingCollector final : public pipeline::StateSink {
 public:
  void on_state(const pipeline::PublishedState& s) override {
    if (s.state.has_estimate && s.state.status == core::TrackStatus::tracking)
      tracking.push_back({s.state.t_ns, s.state.position});
  }
  std::vector<core::TimedPosition> tracking;
};

// Seconds of tracking states farther than far_m from the truth (one state per scan period).
double captured_seconds(const std::vector<core::TimedPosition>& tracking,
                        const std::vector<core::TimedPosition>& truth, double scan_period_s) {
  constexpr double kFarM = 0.5;
  std::size_t far = 0;
  for (const auto& e : tracking)
    if (const auto g = core::interpolate(truth, e.t_ns); g && (*g - e.p).norm() > kFarM) ++far;
  return static_cast<double>(far) * scan_period_s;
}

// The first start of a track and how many there were (runs started by detection).
class StartWatcher final : public pipeline::StateSink {
 public:
  void on_state(const pipeline::PublishedState& s) override {
    if (s.origin == pipeline::TrackOrigin::none || s.started_t_ns == last_) return;
    last_ = s.started_t_ns;
    if (!first) first = s.started_t_ns;
    ++starts;
  }
  std::optional<core::TimeNs> first;
  std::uint64_t starts = 0;

 private:
  core::TimeNs last_ = -1;
};

struct Job {
  std::size_t track;
  std::string method;
};

}  // namespace

EvalRun run_eval(const EvalRequest& q) {
  EvalRun run;
  const auto wall_start = std::chrono::steady_clock::now();
  run.results.methods = q.methods;

  // Known starts first: a capture that cannot be read is reported and left out.
  std::vector<KnownStart> starts;
  std::vector<EvalCapture> captures;
  for (const EvalCapture& c : q.captures) {
    KnownStart s = known_start(c, q.base.scan, q.filter);
    if (!s.error.empty()) {
      (s.no_truth ? run.skipped : run.errors).push_back(c.name + ": " + s.error);
      continue;
    }
    TrackResult t;
    t.name = c.name;
    t.duration_s = core::to_seconds(s.truth.back().t_ns - s.truth.front().t_ns);
    t.turn_rate_radps = mean_turn_rate(s.truth);
    t.truth = s.truth;
    run.results.tracks.push_back(std::move(t));
    starts.push_back(std::move(s));
    captures.push_back(c);
  }

  std::vector<Job> jobs;
  for (std::size_t i = 0; i < captures.size(); ++i)
    for (const auto& m : q.methods) jobs.push_back({i, m});
  run.replays = jobs.size();
  std::vector<MethodResult> outcomes(jobs.size());
  std::vector<std::string> job_errors(jobs.size());

  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::condition_variable changed;
  const auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const Job& job = jobs[j];
      const KnownStart& s = starts[job.track];
      replay::ReplayRequest r;
      const EvalCapture& capture = captures[job.track];
      r.capture = capture.pcap;
      r.topic = capture.topic;
      r.truth = s.world_truth ? std::string{} : capture.truth;  // world truth: scored below
      r.filter = q.filter;
      const bool by_detection = s.detect_start || q.start_by_detection;
      if (!by_detection) {
        r.init = s.position;
        r.init_velocity = s.velocity;
      }
      if (q.start_by_detection && !s.world_truth) {
        r.score_from_ns = s.visible_ns ? s.visible_ns : s.start_ns;
      } else {
        r.start_ns = s.start_ns;
      }
      r.pipeline = q.base;
      r.pipeline.tracker = *method_config(job.method, q.base.tracker);
      r.pipeline.detection.enabled = by_detection;
      StartWatcher starts;
      if (by_detection) r.sinks.push_back(&starts);
      TrackingCollector tracking;
      if (!s.world_truth) r.sinks.push_back(&tracking);
      r.progress = false;
      if (!q.states_dir.empty())
        r.out_csv = q.states_dir + "/" + captures[job.track].name + "." + job.method + ".csv";
      EstimateCollector collector;
      const bool keep = q.keep_estimates.count(job.method) > 0;
      if (keep || s.world_truth) r.sinks.push_back(&collector);
      const replay::ReplayResult result = replay::run_replay(r);
      MethodResult& out = outcomes[j];
      out.states = result.states;
      if (result.error_vs_truth) out.error = *result.error_vs_truth;
      if (s.world_truth) {
        out.alignment = align_truth(collector.estimates, s.truth_world, capture, s.offset,
                                    replay::ReplayResult{}.rule);
        out.error = out.alignment->given_error.value_or(out.alignment->fitted_error);
      }
      if (keep) out.estimates = std::move(collector.estimates);
      const core::TrackerCounters& tc = result.pipeline.tracker;
      out.ends = {tc.lost_no_points, tc.lost_background, tc.lost_diverged};
      if (!s.world_truth)
        out.captured_s = captured_seconds(tracking.tracking, s.truth,
                                          core::to_seconds(r.pipeline.scan.period_ns));
      if (by_detection) {
        out.first_start_ns = starts.first;
        out.starts = starts.starts;
        out.known_start_ns = s.visible_ns ? s.visible_ns : s.start_ns;
      }
      if (result.exit_code != 0)
        job_errors[j] = captures[job.track].name + " (" + job.method + "): " + result.error;
      {
        std::lock_guard lock(mutex);
        ++done;
      }
      changed.notify_one();
    }
  };

  run.jobs = q.jobs > 0 ? q.jobs : std::max(1u, std::thread::hardware_concurrency());
  run.jobs =
      std::min<unsigned>(run.jobs, static_cast<unsigned>(std::max<std::size_t>(1, jobs.size())));
  {
    EvalProgress progress(jobs.size(), q.progress);
    std::vector<std::jthread> pool;
    for (unsigned i = 0; i < run.jobs; ++i) pool.emplace_back(worker);
    std::unique_lock lock(mutex);
    while (done < jobs.size()) {
      changed.wait_for(lock, std::chrono::milliseconds(200));
      const std::size_t now = done;
      lock.unlock();
      progress.update(now);
      lock.lock();
    }
  }

  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!job_errors[j].empty()) run.errors.push_back(job_errors[j]);
    run.results.tracks[jobs[j].track].methods[jobs[j].method] = std::move(outcomes[j]);
  }
  run.results.rule = replay::ReplayResult{}.rule;
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

}  // namespace uavtrack::eval
