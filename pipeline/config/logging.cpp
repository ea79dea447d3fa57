#include "logging.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <utility>

namespace uavtrack::config {

std::optional<spdlog::level::level_enum> parse_log_level(std::string_view name) {
  using spdlog::level::level_enum;
  static constexpr std::array<std::pair<std::string_view, level_enum>, 7> kLevels{{
      {"trace", level_enum::trace},
      {"debug", level_enum::debug},
      {"info", level_enum::info},
      {"warn", level_enum::warn},
      {"error", level_enum::err},
      {"critical", level_enum::critical},
      {"off", level_enum::off},
  }};
  for (const auto& [n, l] : kLevels) {
    if (n == name) return l;
  }
  return std::nullopt;
}

namespace {

// "<N>" with N the syslog priority of the level: journald reads it from the start of a line.
class SyslogPriority final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    int priority = 6;  // info
    switch (msg.level) {
      case spdlog::level::trace:
      case spdlog::level::debug:
        priority = 7;
        break;
      case spdlog::level::info:
        priority = 6;
        break;
      case spdlog::level::warn:
        priority = 4;
        break;
      case spdlog::level::err:
        priority = 3;
        break;
      case spdlog::level::critical:
        priority = 2;
        break;
      default:
        break;
    }
    const char text[3] = {'<', static_cast<char>('0' + priority), '>'};
    dest.append(text, text + 3);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<SyslogPriority>();
  }
};

}  // namespace

bool setup_logging(std::string_view level, bool tty) {
  const auto l = parse_log_level(level);
  if (!l) return false;
  std::shared_ptr<spdlog::logger> logger;
  if (tty) {
    logger = std::make_shared<spdlog::logger>(
        "uavtrack",
        std::make_shared<spdlog::sinks::stderr_color_sink_mt>(spdlog::color_mode::always));
    logger->set_pattern("%H:%M:%S.%e %^%l%$ %v");
  } else {
    // Plain lines: journald stamps them. Under journald (JOURNAL_STREAM set) each line starts
    // with its syslog priority, so that `journalctl -p` filters by level.
    logger = std::make_shared<spdlog::logger>("uavtrack",
                                              std::make_shared<spdlog::sinks::stderr_sink_mt>());
    if (std::getenv("JOURNAL_STREAM") != nullptr) {
      auto formatter = std::make_unique<spdlog::pattern_formatter>();
      formatter->add_flag<SyslogPriority>('*').set_pattern("%*%l: %v");
      logger->set_formatter(std::move(formatter));
    } else {
      logger->set_pattern("%l: %v");
    }
  }
  logger->set_level(*l);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(std::move(logger));
  return true;
}

bool setup_logging(std::string_view level) {
  return setup_logging(level, isatty(STDERR_FILENO) == 1);
}

}  // namespace uavtrack::config
