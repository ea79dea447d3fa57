// `uavtrack record` onto a disk that fills up (a 2 MB tmpfs the test mounts): it stops with a
// clear message and a non-zero exit, and the capture it leaves is readable by tcpdump to its last
// whole record.

#include <sys/mount.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "daemon_process.hpp"
#include "synthetic_capture.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::ChildProcess;

namespace {

// A tmpfs of `size` mounted on `path` for the test's lifetime.
class SmallDisk {
 public:
  SmallDisk(std::string path, const char* size) : path_(std::move(path)) {
    std::filesystem::create_directories(path_);
    mounted_ =
        ::mount("tmpfs", path_.c_str(), "tmpfs", 0, (std::string("size=") + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
  }
  bool ok() const { return mounted_; }

 private:
  std::string path_;
  bool mounted_ = false;
};

std::string output_of(const std::string& command, int& exit_code) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace

TEST_CASE("record onto a full disk stops with a clear error and leaves a readable capture") {
  if (!daemon_test::can_make_namespaces() || daemon_test::run_quietly("command -v tcpdump") != 0) {
    WARN("skipped: needs root (a tmpfs, a network namespace) and tcpdump");
    return;
  }
  TempDir dir("record-full");
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 3;
  spec.trajectory = synthetic::straight({8.0, 0.0, 1.0}, Eigen::Vector3d::Zero());
  spec.seconds = 2.0;
  REQUIRE(capture::write_synthetic_capture(spec, dir.file("hover.pcap"), dir.file("hover.tum")).ok);
  const SmallDisk disk(dir.file("disk"), "2m");
  REQUIRE(disk.ok());
  const std::string out = dir.file("disk/field.pcap");

  const daemon_test::PrivateNetns ns("uavtrack-record-full-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  ChildProcess emulator({UAVTRACK_BINARY, "emulate", "--capture", dir.file("hover.pcap"), "--loop",
                         "--broadcast-interval", "0.1"},
                        dir.file("emulate.log"));
  // 2,500 packets of 1,362 bytes a second fill 2 MB in under a second.
  ChildProcess record(
      {UAVTRACK_BINARY, "record", "--out", out, "--bind", "127.0.0.1", "--seconds", "20"},
      dir.file("record.log"));
  const daemon_test::LogsOnFailure logs({&emulator, &record});
  const auto status = record.wait_exit(10s);
  REQUIRE(status.has_value());
  REQUIRE(WIFEXITED(*status));
  CHECK(WEXITSTATUS(*status) == 1);
  const std::string log = record.log();
  CHECK_THAT(log, Catch::Contains("field.pcap: writing failed (No space left on device)"));
  unsigned long long kept = 0;
  const std::size_t at = log.find("recording stopped: ");
  REQUIRE(at != std::string::npos);
  REQUIRE(std::sscanf(log.c_str() + at, "recording stopped: %llu datagrams kept", &kept) == 1);
  CHECK(kept > 1000);

  int tcpdump_exit = -1;
  const std::string packets =
      output_of("tcpdump -n -r '" + out + "' 2>/dev/null | wc -l", tcpdump_exit);
  CHECK(std::stoull(packets) == kept);
  const std::string rc =
      output_of("tcpdump -n -r '" + out + "' >/dev/null 2>&1; echo $?", tcpdump_exit);
  CHECK(rc == "0\n");  // no truncated record at the end
}
