#include "uavtrack/horizon/horizon_point_feed.hpp"

namespace uavtrack::horizon {

std::shared_ptr<HorizonPointFeed> HorizonPointFeed::make(const SuiteSpec& suite,
                                                         const TrackSpec& track, std::uint64_t seed,
                                                         bool loop, std::string& error) {
  const auto spec = suite.scenes.find(track.scene);
  if (spec == suite.scenes.end()) {
    error = "no scene " + track.scene;
    return nullptr;
  }
  auto scene = build_scene(spec->second, track.uav, error);
  if (!scene) return nullptr;
  return std::shared_ptr<HorizonPointFeed>(new HorizonPointFeed(
      std::move(*scene), suite.sensor, track_seed(seed, track.name), track.duration_s, loop));
}

HorizonPointFeed::HorizonPointFeed(Scene scene, SensorConfig sensor, std::uint64_t seed,
                                   double duration_s, bool loop)
    : scene_(std::make_unique<Scene>(std::move(scene))),
      sensor_(sensor),
      seed_(seed),
      duration_s_(duration_s),
      loop_(loop) {}

void HorizonPointFeed::fill(const driver::emulator::PointRequest& request,
                            std::span<core::Point> out) {
  const std::lock_guard lock(mutex_);
  if (!sim_ || sensor_.record_interval_ns != request.record_interval_ns) {
    // The pattern follows the emulator's record rate (it depends on the data type asked for).
    sensor_.record_interval_ns = request.record_interval_ns;
    sensor_.returns = static_cast<int>(request.returns_per_record);
    sim_ = std::make_unique<TrackSimulator>(sensor_, *scene_, seed_);
    next_ = 0;
  }
  for (std::size_t i = 0; i < request.records; ++i) {
    if (sim_->record_time_s(next_) >= duration_s_) {
      if (!loop_) {
        finished_ = true;
        return;
      }
      sim_ = std::make_unique<TrackSimulator>(sensor_, *scene_, seed_);
      next_ = 0;
    }
    const Firing f = sim_->fire(next_++);
    const std::size_t slot = i * request.returns_per_record;
    if (slot < out.size()) out[slot] = f.point;
    if (request.returns_per_record > 1 && slot + 1 < out.size()) out[slot + 1] = f.second;
  }
}

bool HorizonPointFeed::finished() const {
  const std::lock_guard lock(mutex_);
  return finished_;
}

}  // namespace uavtrack::horizon
