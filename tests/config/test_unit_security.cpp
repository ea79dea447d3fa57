// The service unit as shipped: its hardening as systemd-analyze rates it, and the settings the
// daemon relies on.

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

std::string read_file(const char* path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command and returns its standard output; rc its exit status.
std::string capture(const std::string& command, int& rc) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) {
    rc = -1;
    return out;
  }
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  rc = ::pclose(p);
  return out;
}

}  // namespace

TEST_CASE("systemd-analyze rates the unit's exposure at 2.0 or less") {
  int rc = 0;
  capture("command -v systemd-analyze", rc);
  if (rc != 0) {
    WARN("skipped: systemd-analyze is not installed (Debian package systemd)");
    return;
  }
  const std::string out =
      capture(std::string("systemd-analyze security --offline=true --no-pager ") +
                  UAVTRACK_UNIT_FILE + " 2>&1",
              rc);
  INFO(out);
  const std::regex overall(R"(Overall exposure level for uavtrack\.service: ([0-9]+\.[0-9]+))");
  std::smatch m;
  REQUIRE(std::regex_search(out, m, overall));
  const double exposure = std::stod(m[1].str());
  WARN("exposure " << exposure);
  CHECK(exposure <= 2.0);
}

TEST_CASE("the unit is Type=notify with a watchdog, restarts on failure and runs unprivileged") {
  const std::string unit = read_file(UAVTRACK_UNIT_FILE);
  REQUIRE_FALSE(unit.empty());
  const auto has = [&](const char* line) {
    return std::regex_search(unit, std::regex(std::string("(^|\n)") + line + "(\n|$)"));
  };
  CHECK(has("Type=notify"));
  CHECK(has("NotifyAccess=main"));
  CHECK(has("WatchdogSec=[0-9]+s?"));
  CHECK(has("Restart=on-failure"));
  CHECK(has("User=uavtrack"));
  CHECK(has("ExecStart=/usr/bin/uavtrack run .*"));
  CHECK(has("NoNewPrivileges=yes"));
  CHECK(has("CapabilityBoundingSet="));
  // The user the unit names is the one sysusers.d makes.
  const std::string sysusers = read_file(UAVTRACK_SYSUSERS_FILE);
  CHECK(std::regex_search(sysusers, std::regex(R"((^|\n)u uavtrack )")));
}
