// Every command that reads the daemon's configuration takes it the same way: -c/--config FILE and
// --set KEY=VALUE (repeatable, on top of the file or of the defaults), and refuses a bad key or
// value with the key named, before it reads the recording.

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "program_output.hpp"
#include "temp_dir.hpp"

namespace {

using daemon_test::Output;

Output run(const std::string& args) {
  return daemon_test::run_program(std::string(UAVTRACK_BINARY) + " " + args);
}

const std::string kSample = std::string(UAVTRACK_SAMPLES) + "/circle.pcap";

}  // namespace

TEST_CASE("run, replay, detect, eval, calibrate and watch list -c/--config and --set") {
  const char* command = GENERATE("run", "replay", "detect", "eval", "calibrate", "watch");
  const Output help = run(std::string(command) + " --help");
  INFO(command << ":\n" << help.text);
  CHECK(help.exit_code == 0);
  CHECK(help.text.find("-c,--config") != std::string::npos);
  CHECK(help.text.find("--set KEY=VALUE") != std::string::npos);
}

TEST_CASE(
    "overrides without a file apply to the defaults, a bad key or value is refused and named") {
  const std::string quiet = " --quiet --init 14,0,1.5";
  const Output ok = run("replay " + kSample + quiet + " --set tracker.model=kf_cv");
  INFO(ok.text);
  CHECK(ok.exit_code == 0);
  const Output bad_key = run("replay " + kSample + quiet + " --set tracker.no_such_key=1");
  CHECK(bad_key.exit_code == 2);
  CHECK(bad_key.text.find("tracker.no_such_key") != std::string::npos);
  const Output bad_value = run("detect " + kSample + " --set detect.every_scans=0");
  CHECK(bad_value.exit_code == 2);
  CHECK(bad_value.text.find("detect.every_scans") != std::string::npos);
  const Output bad_url = run("watch --seconds 1 --set lcm.url=udpm://1.2.3.4:7667");
  CHECK(bad_url.exit_code == 2);
  CHECK(bad_url.text.find("lcm.url") != std::string::npos);
}

TEST_CASE("every command that writes JSON takes --json FILE or - for stdout") {
  const std::string command = GENERATE(
      std::string(UAVTRACK_BINARY) + " detect", std::string(UAVTRACK_BINARY) + " eval",
      std::string(UAVTRACK_BENCH_BINARY) + " tracker",
      std::string(UAVTRACK_BENCH_BINARY) + " replay", std::string(UAVTRACK_BENCH_BINARY) + " bag",
      std::string(UAVTRACK_BENCH_BINARY) + " decode",
      std::string(UAVTRACK_BENCH_BINARY) + " pipeline",
      std::string(UAVTRACK_BENCH_BINARY) + " detect");
  const Output help = daemon_test::run_program(command + " --help");
  INFO(command << ":\n" << help.text);
  CHECK(help.exit_code == 0);
  CHECK(help.text.find("--json FILE|-") != std::string::npos);
}

TEST_CASE("the JSON alone on stdout with a dash, beside the text with a file") {
  TempDir dir("json-option");
  const std::string bench = std::string(UAVTRACK_BENCH_BINARY) + " decode --packets 2000";
  const Output alone = daemon_test::run_program(bench + " --json -");
  CHECK(alone.exit_code == 0);
  CHECK(alone.text.rfind("{\"packets\": 2000", 0) == 0);
  const Output beside = daemon_test::run_program(bench + " --json " + dir.file("decode.json"));
  CHECK(beside.exit_code == 0);
  CHECK(beside.text.find("ns per packet") != std::string::npos);
  std::ifstream file(dir.file("decode.json"));
  std::string json;
  std::getline(file, json);
  CHECK(json.rfind("{\"packets\": 2000", 0) == 0);
}
