#include "record_command.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include "device_options.hpp"
#include "live_ingest.hpp"

namespace uavtrack::live {

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct RecordArgs {
  DeviceArgs device;
  std::string out;
  double rotate_mb = 0.0;
  double rotate_seconds = 0.0;
  double seconds = 0.0;  // 0: until SIGINT or SIGTERM
};

int run(const RecordArgs& a) {
  std::string error;
  const auto config = session_config(a.device, error);
  if (!config) {
    std::fprintf(stderr, "uavtrack record: %s\n", error.c_str());
    return 2;
  }
  driver::RotatingPcapWriter writer(a.out, {static_cast<std::uint64_t>(a.rotate_mb * 1e6),
                                            static_cast<std::int64_t>(a.rotate_seconds * 1e9)});
  if (!writer.ok()) {
    std::fprintf(stderr, "uavtrack record: %s\n", writer.error().c_str());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    LiveIngest ingest(*config, nullptr, &writer, [](const driver::SessionEvent& e) {
      std::fprintf(stderr, "device: %s\n", e.text.c_str());
    });
    ingest.start();
    std::fprintf(stderr, "recording to %s (data port %u); Ctrl-C to stop\n", a.out.c_str(),
                 static_cast<unsigned>(ingest.data_port()));
    const auto start = std::chrono::steady_clock::now();
    // A failed write (a full disk) ends the recording: what follows could not be kept either.
    while (!g_stop.load() && ingest.record_failures() == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (a.seconds > 0.0 &&
          std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(a.seconds))
        break;
    }
    ingest.stop();
    const bool closed = writer.close();
    if (!closed || ingest.record_failures() > 0) {
      std::fprintf(
          stderr, "uavtrack record: %s\n",
          writer.error().empty() ? "a datagram could not be written" : writer.error().c_str());
      std::printf("recording stopped: %llu datagrams kept in %llu file(s), last %s\n",
                  static_cast<unsigned long long>(writer.records()),
                  static_cast<unsigned long long>(writer.files()), writer.current_path().c_str());
      return 1;
    }
    std::printf("recorded %llu datagrams in %llu file(s), last %s\n",
                static_cast<unsigned long long>(writer.records()),
                static_cast<unsigned long long>(writer.files()), writer.current_path().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavtrack record: %s\n", e.what());
    return 2;
  }
}
}  // namespace

void add_record_command(CLI::App& app) {
  auto a = std::make_shared<RecordArgs>();
  CLI::App* c = app.add_subcommand(
      "record", "Record the device's datagrams into pcap (no capture privileges needed)");
  c->add_option("--out", a->out, "Capture to write; with rotation NAME-0000.pcap, ...")->required();
  c->add_option("--rotate-mb", a->rotate_mb, "Start a new file at this size (MB)")
      ->check(CLI::Range(0.01, 1e6));
  c->add_option("--rotate-seconds", a->rotate_seconds, "Start a new file after this long")
      ->check(CLI::Range(0.1, 1e7));
  c->add_option("--seconds", a->seconds, "Stop after this long (default: on SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 1e7));
  add_device_options(*c, a->device);
  c->callback([a] {
    const int code = run(*a);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::live
