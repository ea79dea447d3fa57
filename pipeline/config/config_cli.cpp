#include "config_cli.hpp"

namespace uavtrack::config {

const char* default_config_path() { return UAVTRACK_DEFAULT_CONFIG; }

void add_config_options(CLI::App& app, ConfigArgs& args) {
  app.add_option("-c,--config", args.path, "configuration file (YAML)")->capture_default_str();
  app.add_option(
         "--set", args.sets,
         "override one key, e.g. --set tracker.model=kf_cv --set track.start_position=[1,2,3]")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
  app.add_option("--log-level", args.log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_flag("--check-config", args.check_only,
               "check the configuration (with the overrides) and exit: 0 valid, 1 not");
  app.add_flag("--print-config", args.print,
               "print the configuration in effect (with the overrides) as YAML and exit");
}

std::vector<std::string> overrides_of(const ConfigArgs& args) {
  std::vector<std::string> out = args.sets;
  if (!args.log_level.empty()) out.push_back("log.level=" + args.log_level);
  return out;
}

LoadResult load_config(const ConfigArgs& args) {
  return load_config(args.path, overrides_of(args));
}

}  // namespace uavtrack::config
