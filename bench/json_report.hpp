#pragma once
// A benchmark's figures as --json FILE|- asks for them.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "json_output.hpp"

namespace uavtrack::bench {

// Writes json where out says (exit code 2 when the file cannot be written); true when the text
// report is still wanted on stdout.
inline bool report_json(const char* command, const config::JsonOutput& out,
                        const std::string& json) {
  std::string error;
  if (!config::write_json(out, json, error)) {
    std::fprintf(stderr, "uavtrack-bench %s: %s\n", command, error.c_str());
    throw CLI::RuntimeError(2);
  }
  return !out.to_stdout();
}

}  // namespace uavtrack::bench
