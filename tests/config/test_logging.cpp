#include <spdlog/spdlog.h>

#include <catch2/catch.hpp>

#include "logging.hpp"

using uavtrack::config::parse_log_level;
using uavtrack::config::setup_logging;

TEST_CASE("log levels by name") {
  CHECK(parse_log_level("trace") == spdlog::level::trace);
  CHECK(parse_log_level("info") == spdlog::level::info);
  CHECK(parse_log_level("error") == spdlog::level::err);
  CHECK(parse_log_level("off") == spdlog::level::off);
  CHECK_FALSE(parse_log_level("loud"));
  CHECK_FALSE(parse_log_level("INFO"));
}

TEST_CASE("setup_logging sets the default logger's level, and refuses unknown levels") {
  REQUIRE(setup_logging("warn", false));
  CHECK(spdlog::default_logger()->level() == spdlog::level::warn);
  REQUIRE(setup_logging("debug", true));
  CHECK(spdlog::default_logger()->level() == spdlog::level::debug);
  CHECK_FALSE(setup_logging("chatty", false));
  CHECK(spdlog::default_logger()->level() == spdlog::level::debug);
}
