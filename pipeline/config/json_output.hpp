#pragma once
// --json FILE|-, the same on every command that writes JSON (detect, eval, every uavtrack-bench
// subcommand): the JSON goes to FILE, or with "-" to stdout in place of the text report.

#include <CLI/CLI.hpp>
#include <string>

namespace uavtrack::config {

struct JsonOutput {
  std::string path;  // "": no JSON; "-": stdout
  bool wanted() const { return !path.empty(); }
  bool to_stdout() const { return path == "-"; }
};

// what: what the JSON holds, for the option's help.
void add_json_option(CLI::App& cmd, JsonOutput& out, const std::string& what);

// Writes text (a newline added at its end if it has none) where out says; false with error set
// ("--json FILE: cannot write") when the file cannot be written. Nothing when !out.wanted().
bool write_json(const JsonOutput& out, const std::string& text, std::string& error);

}  // namespace uavtrack::config
