#include "json_output.hpp"

#include <cstdio>
#include <fstream>

namespace uavtrack::config {

void add_json_option(CLI::App& cmd, JsonOutput& out, const std::string& what) {
  cmd.add_option("--json", out.path,
                 what + " as JSON into FILE, or with - on stdout (no text then)")
      ->type_name("FILE|-");
}

bool write_json(const JsonOutput& out, const std::string& text, std::string& error) {
  if (!out.wanted()) return true;
  const bool newline = !text.empty() && text.back() != '\n';
  if (out.to_stdout()) {
    std::fputs(text.c_str(), stdout);
    if (newline) std::fputc('\n', stdout);
    std::fflush(stdout);
    return true;
  }
  std::ofstream file(out.path, std::ios::binary | std::ios::trunc);
  file << text;
  if (newline) file << '\n';
  file.flush();
  if (!file) {
    error = "--json " + out.path + ": cannot write";
    return false;
  }
  return true;
}

}  // namespace uavtrack::config
