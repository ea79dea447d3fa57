#pragma once
// spdlog for the daemon: plain lines on stderr without colour or time when not on a terminal
// (journald adds the time and takes the priority from the level), coloured with the time when
// on one.

#include <spdlog/common.h>

#include <optional>
#include <string_view>

namespace uavtrack::config {

// trace, debug, info, warn, error, critical, off; nullopt for anything else.
std::optional<spdlog::level::level_enum> parse_log_level(std::string_view name);

// Makes the default logger write to stderr at `level`; false (and nothing changed) when the
// level is not a known name. tty: stderr is a terminal (isatty(STDERR_FILENO)).
bool setup_logging(std::string_view level, bool tty);

// setup_logging with tty from isatty(STDERR_FILENO).
bool setup_logging(std::string_view level);

}  // namespace uavtrack::config
