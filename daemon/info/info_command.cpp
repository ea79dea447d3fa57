#include "info_command.hpp"

#include <cstdio>
#include <memory>

#include "uavtrack/recording/recording_info.hpp"

namespace uavtrack::info {

namespace {
struct InfoArgs {
  std::string file;
  recording::RecordingOptions options;
};

int run(const InfoArgs& a) {
  const recording::RecordingInfo info = recording::describe_recording(a.file, a.options);
  std::fputs(info.text.c_str(), stdout);
  if (info.error.empty()) return 0;
  std::fprintf(stderr, "uavtrack info: %s\n", info.error.c_str());
  return info.cannot_open ? 2 : 3;
}
}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* c = app.add_subcommand(
      "info", "What a recording holds: kind, length, streams or topics, counts, timestamp type");
  c->add_option("file", args->file,
                "Recording: pcap/pcapng capture, ROS 1 bag or Livox Viewer .lvx")
      ->required();
  c->add_option("--data-port", args->options.filter.data_port,
                "UDP port of the point data in a capture")
      ->capture_default_str();
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::info
