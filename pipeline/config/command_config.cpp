#include "command_config.hpp"

namespace uavtrack::config {

void add_command_config_options(CLI::App& cmd, CommandConfigArgs& args, const std::string& what) {
  cmd.add_option("-c,--config", args.path, "The daemon's YAML configuration: " + what);
  cmd.add_option("--set", args.sets,
                 "Override one key, e.g. --set tracker.model=kf_cv (repeatable; on top of "
                 "--config, or of the defaults)")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

LoadResult load_command_config(const CommandConfigArgs& args) {
  if (!args.path.empty()) return load_config(args.path, args.sets);
  return parse_config("{}\n", "the defaults", args.sets);
}

}  // namespace uavtrack::config
