// The `uavtrack` users install is only the product: no benchmark subcommand, and the global
// operator new is the C++ library's, not the benchmarks' allocation counter; the benchmarks run
// from `uavtrack-bench` beside it.

#include <catch2/catch.hpp>
#include <string>

#include "program_output.hpp"

namespace {
using daemon_test::Output;
Output run(const std::string& command) { return daemon_test::run_program(command); }
}  // namespace

TEST_CASE("uavtrack has no bench subcommand and does not replace operator new") {
  const Output help = run(std::string(UAVTRACK_BINARY) + " --help");
  CHECK(help.exit_code == 0);
  CHECK(help.text.find("replay") != std::string::npos);
  CHECK(help.text.find("bench") == std::string::npos);
  CHECK(run(std::string(UAVTRACK_BINARY) + " bench tracker").exit_code != 0);
  // A definition of operator new(unsigned long) in the program itself ('T'), not an import.
  const Output symbols = run("nm -C " + std::string(UAVTRACK_BINARY));
  REQUIRE(symbols.exit_code == 0);
  CHECK(symbols.text.find(" T operator new(unsigned long)") == std::string::npos);
  const Output bench_symbols = run("nm -C " + std::string(UAVTRACK_BENCH_BINARY));
  CHECK(bench_symbols.text.find(" T operator new(unsigned long)") != std::string::npos);
}

TEST_CASE("uavtrack and uavtrack-bench start without OpenCV, which their module brings") {
  // OpenCV and the libraries it pulls in were about three fifths of the process start; what needs
  // it (the YOLO detector, the detect command's pictures) loads libuavtrack_opencv.so.
  for (const std::string binary : {UAVTRACK_BINARY, UAVTRACK_BENCH_BINARY}) {
    const Output libraries = run("ldd " + binary);
    INFO(binary);
    REQUIRE(libraries.exit_code == 0);
    CHECK(libraries.text.find("libc.so") != std::string::npos);
    CHECK(libraries.text.find("libopencv") == std::string::npos);
  }
}

TEST_CASE("uavtrack starts without libpcap and libsystemd, opened where a command needs them") {
  // With what they pull in (D-Bus, compressors, libgcrypt), about a fifth of what was left of the
  // process start; captures and the service manager's notifications open them on use.
  for (const std::string binary : {UAVTRACK_BINARY, UAVTRACK_BENCH_BINARY}) {
    const Output libraries = run("ldd " + binary);
    INFO(binary);
    REQUIRE(libraries.exit_code == 0);
    CHECK(libraries.text.find("libpcap") == std::string::npos);
    CHECK(libraries.text.find("libsystemd") == std::string::npos);
  }
}

TEST_CASE("uavtrack-bench runs the tracker benchmark and counts allocations") {
  const Output r =
      run(std::string(UAVTRACK_BENCH_BINARY) + " tracker --scans 10 --reference-scans 5 --json -");
  REQUIRE(r.exit_code == 0);
  CHECK(r.text.find("\"allocs_per_scan\"") != std::string::npos);
  CHECK(r.text.find("\"dual_us_median\"") != std::string::npos);
}

TEST_CASE("uavtrack --version names the version and the commit it was built from") {
  const Output v = run(std::string(UAVTRACK_BINARY) + " --version");
  CHECK(v.exit_code == 0);
  CHECK(v.text.rfind("uavtrack " UAVTRACK_VERSION " (commit ", 0) == 0);
}
