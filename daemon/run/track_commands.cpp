#include "track_commands.hpp"

#include <spdlog/spdlog.h>

namespace uavtrack::run {

TrackCommands::TrackCommands(const config::DaemonConfig& cfg, pipeline::TrackingPipeline& pipe)
    : cfg_(cfg), pipe_(pipe), init_mode_(cfg.track.init_mode) {}

void TrackCommands::start_from_config() {
  if (cfg_.track.init_mode != config::InitMode::position || !cfg_.track.start_position) return;
  const std::lock_guard lock(command_mutex_);
  pipe_.command_start(*cfg_.track.start_position, cfg_.track.start_velocity,
                      pipeline::TrackOrigin::position);
}

bool TrackCommands::restart_at_position() {
  {
    const std::lock_guard lock(mode_mutex_);
    if (init_mode_ != config::InitMode::position || !cfg_.track.start_position) return false;
  }
  spdlog::info("no track: starting again at track.start_position");
  const std::lock_guard lock(command_mutex_);
  return pipe_.command_start(*cfg_.track.start_position, cfg_.track.start_velocity,
                             pipeline::TrackOrigin::position);
}

config::InitMode TrackCommands::init_mode() const {
  const std::lock_guard lock(mode_mutex_);
  return init_mode_;
}

std::unique_ptr<lcm_io::LcmCommandListener> TrackCommands::make_listener(lcm::LCM& command_lcm) {
  if (!cfg_.lcm.accept_commands) return nullptr;
  lcm_io::CommandLimits limits;
  limits.max_abs_position_m = cfg_.track.max_abs_position_m;
  limits.max_abs_velocity_mps = cfg_.track.max_abs_velocity_mps;
  limits.detect_available = true;
  return std::make_unique<lcm_io::LcmCommandListener>(
      command_lcm, cfg_.lcm.command_channel, limits, [this](const lcm_io::Command& c) { obey(c); },
      [this](const std::string& reason) { refused(reason); });
}

void TrackCommands::obey(const lcm_io::Command& c) {
  std::uint64_t left_out = 0;
  if (command_log_.allow(pipeline::monotonic_ns(), left_out)) {
    if (left_out > 0) spdlog::info("{} more commands since the last line", left_out);
    spdlog::info("command: {}", lcm_io::describe(c));
  }
  const auto queued = [this](bool ok) {
    if (!ok) queue_full_.fetch_add(1, std::memory_order_relaxed);
  };
  switch (c.kind) {
    case lcm_io::Command::Kind::start: {
      const std::lock_guard lock(command_mutex_);
      queued(pipe_.command_start(c.position, c.velocity));
      break;
    }
    case lcm_io::Command::Kind::reset: {
      const std::lock_guard lock(command_mutex_);
      queued(pipe_.command_reset());
      break;
    }
    case lcm_io::Command::Kind::set_init_mode: {
      const std::lock_guard lock(mode_mutex_);
      init_mode_ = c.init_mode;
      pipe_.set_auto_init(c.init_mode == config::InitMode::detect);
      break;
    }
  }
}

void TrackCommands::refused(const std::string& reason) {
  std::uint64_t left_out = 0;
  if (!refusal_log_.allow(pipeline::monotonic_ns(), left_out)) return;
  if (left_out > 0) {
    spdlog::warn("command refused: {} ({} more refused since the last line)", reason, left_out);
  } else {
    spdlog::warn("command refused: {}", reason);
  }
}

}  // namespace uavtrack::run
