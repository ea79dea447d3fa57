// `uavtrack run --check-config` refuses what `run` would refuse, naming the problem: a directory
// given as the configuration, an LCM URL liblcm cannot use, a number that is not finite. `run`
// refuses the same configuration with the same words.

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "temp_dir.hpp"

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& args) {
  Outcome o;
  FILE* p = ::popen((std::string(UAVTRACK_BINARY) + " " + args + " 2>&1").c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) o.output.append(buf, n);
  const int status = ::pclose(p);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace

TEST_CASE("the configuration check refuses a directory, naming it") {
  TempDir dir("check-dir");
  const Outcome o = run("run --check-config -c " + dir.path.string());
  INFO(o.output);
  CHECK(o.exit_code == 1);
  CHECK_THAT(o.output, Catch::Contains("expected a readable YAML file, got a directory"));
  CHECK_THAT(o.output, !Catch::Contains("configuration OK"));
}

TEST_CASE("the configuration check and run refuse an LCM URL liblcm cannot use, alike") {
  TempDir dir("check-url");
  const auto config = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.file(name)) << text;
    return dir.file(name);
  };
  const std::string port = config("port.yaml", "lcm:\n  url: udpm://239.255.76.67:99999?ttl=0\n");
  const std::string scheme = config("scheme.yaml", "lcm:\n  url: tcp://10.0.0.1:7667\n");
  const std::string nan = config("nan.yaml", "tracker:\n  search_sigma: .nan\n");

  const Outcome checked = run("run --check-config -c " + port);
  INFO(checked.output);
  CHECK(checked.exit_code == 1);
  CHECK_THAT(checked.output, Catch::Contains("port.yaml:2:8: lcm.url") &&
                                 Catch::Contains("port '99999' is not in 1-65535"));
  const Outcome started = run("run -c " + port);
  INFO(started.output);
  CHECK(started.exit_code == 1);
  CHECK_THAT(started.output, Catch::Contains("port '99999' is not in 1-65535"));

  const Outcome unknown = run("run --check-config -c " + scheme);
  CHECK(unknown.exit_code == 1);
  CHECK_THAT(unknown.output, Catch::Contains("unknown provider 'tcp'"));
  const Outcome not_finite = run("run --check-config -c " + nan);
  CHECK(not_finite.exit_code == 1);
  CHECK_THAT(not_finite.output, Catch::Contains("got '.nan' (not a finite number)"));
}
