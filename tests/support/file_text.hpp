#pragma once
// A whole file's bytes as a string ("" when it cannot be read), for tests that check output files.

#include <fstream>
#include <iterator>
#include <string>

inline std::string read_file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
