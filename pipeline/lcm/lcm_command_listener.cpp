#include "lcm_command_listener.hpp"

#include <chrono>
#include <span>
#include <string_view>
#include <utility>

#include "command_decoder.hpp"

namespace uavtrack::lcm_io {

namespace {
constexpr int kPollMs = 100;  // how long stop() may wait for the thread
// Messages liblcm keeps for this thread; beyond, it drops them without telling anyone. Handling
// one takes microseconds, so 10,000 (about 2 MB) is a second of a 10 kHz flood.
constexpr int kQueueCapacity = 10'000;
}  // namespace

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
  if (subscription_ != nullptr) subscription_->setQueueCapacity(kQueueCapacity);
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
  // Every byte here comes from whoever reaches the multicast group: nothing may escape.
  try {
    handle(std::span<const std::uint8_t>(static_cast<const std::uint8_t*>(rbuf->data),
                                         rbuf->data_size));
  } catch (...) {
    count(false, "command handling failed", "command handling failed");
  }
}

void LcmCommandListener::handle(std::span<const std::uint8_t> bytes) {
  const DecodedCommand decoded = decode_command(bytes);
  ParsedCommand parsed;
  std::string seen;
  if (!decoded.message) {
    parsed.refusal = decoded.error;
    seen = "undecodable message";
  } else {
    parsed = parse_command(*decoded.message, limits_);
    seen = parsed.ok() ? describe(*parsed.command)
                       : "kind " + std::to_string(decoded.message->kind) + " (refused)";
  }
  count(parsed.ok(), seen, parsed.refusal);
  if (parsed.ok()) {
    if (on_command_) on_command_(*parsed.command);
  } else if (on_refusal_) {
    on_refusal_(parsed.refusal);
  }
}

void LcmCommandListener::count(bool accepted, const std::string& seen, const std::string& refusal) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.received;
  counters_.last_command = seen;
  if (accepted) {
    ++counters_.accepted;
  } else {
    ++counters_.refused;
    counters_.last_refusal = refusal;
  }
}

}  // namespace uavtrack::lcm_io
