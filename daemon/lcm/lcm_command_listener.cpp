#include "lcm_command_listener.hpp"

#include <chrono>
#include <string_view>
#include <utility>

namespace uavtrack::lcm_io {

namespace {
constexpr int kPollMs = 100;  // how long stop() may wait for the thread
}

LcmCommandListener::LcmCommandListener(lcm::LCM& lcm, std::string channel, CommandLimits limits,
                                       Callback on_command, RefusalCallback on_refusal)
    : lcm_(lcm),
      channel_(std::move(channel)),
      limits_(limits),
      on_command_(std::move(on_command)),
      on_refusal_(std::move(on_refusal)) {
  // The channel is a regular expression to LCM: anchor it so that only this channel matches.
  std::string pattern;
  for (const char ch : channel_) {
    if (std::string_view(".[]{}()\\*+?^$|").find(ch) != std::string_view::npos) pattern += '\\';
    pattern += ch;
  }
  subscription_ = lcm_.subscribe(pattern, &LcmCommandListener::on_message, this);
  if (subscription_ != nullptr) subscription_->setQueueCapacity(100);
}

LcmCommandListener::~LcmCommandListener() {
  stop();
  if (subscription_ != nullptr) lcm_.unsubscribe(subscription_);
}

void LcmCommandListener::start() {
  if (thread_.joinable()) return;
  stopping_.store(false);
  thread_ = std::thread([this] { run(); });
}

void LcmCommandListener::stop() {
  stopping_.store(true);
  if (thread_.joinable()) thread_.join();
}

int LcmCommandListener::poll(int timeout_ms) { return lcm_.handleTimeout(timeout_ms); }

void LcmCommandListener::run() {
  while (!stopping_.load()) {
    if (lcm_.handleTimeout(kPollMs) < 0) {
      // LCM failed (e.g. no network): do not spin.
      std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
    }
  }
}

CommandCounters LcmCommandListener::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

void LcmCommandListener::on_message(const lcm::ReceiveBuffer* rbuf,
                                    const std::string& /*channel*/) {
  uavtrack::track_command_t m;
  ParsedCommand parsed;
  std::string seen;
  if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) {
    parsed.refusal = "undecodable message of " + std::to_string(rbuf->data_size) +
                     " bytes (not a uavtrack.track_command_t)";
    seen = "undecodable message";
  } else {
    parsed = parse_command(m, limits_);
    seen =
        parsed.ok() ? describe(*parsed.command) : "kind " + std::to_string(m.kind) + " (refused)";
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.received;
    counters_.last_command = seen;
    if (parsed.ok()) {
      ++counters_.accepted;
    } else {
      ++counters_.refused;
      counters_.last_refusal = parsed.refusal;
    }
  }
  if (parsed.ok()) {
    if (on_command_) on_command_(*parsed.command);
  } else if (on_refusal_) {
    on_refusal_(parsed.refusal);
  }
}

}  // namespace uavtrack::lcm_io
