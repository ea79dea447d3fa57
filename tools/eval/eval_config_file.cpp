#include "eval_config_file.hpp"

#include <cstdio>

namespace uavtrack::eval {

std::optional<config::DaemonConfig> apply_config_file(const config::CommandConfigArgs& args,
                                                      const char* command, EvalRequest& q) {
  const config::LoadResult loaded = config::load_command_config(args);
  if (!loaded.ok()) {
    std::fprintf(stderr, "%s: %s\n", command, loaded.describe().c_str());
    return std::nullopt;
  }
  q.base.tracker = config::tracker_config(loaded.config);
  q.base.scan = loaded.config.scan;
  q.filter.data_port = loaded.config.device.data_port;
  return loaded.config;
}

}  // namespace uavtrack::eval
