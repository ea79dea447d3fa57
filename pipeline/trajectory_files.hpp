#pragma once
// State sinks that write files: the TUM trajectory (t x y z qx qy qz qw, sensor time in seconds,
// one line per scan with a state) and an extended CSV.

#include <cstdio>
#include <string>

#include "state_sink.hpp"

namespace uavtrack::pipeline {

// A file opened for writing; ok() false and error() naming it when it cannot be.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  bool ok() const { return f_ != nullptr; }
  const std::string& error() const { return error_; }
  std::FILE* get() const { return f_; }

 private:
  std::FILE* f_ = nullptr;
  std::string error_;
};

class TumWriter final : public StateSink {
 public:
  explicit TumWriter(std::FILE* out) : out_(out) {}
  void on_state(const PublishedState& s) override;
  std::uint64_t lines() const { return lines_; }

 private:
  std::FILE* out_;
  std::uint64_t lines_ = 0;
};

class CsvWriter final : public StateSink {
 public:
  explicit CsvWriter(std::FILE* out);
  void on_state(const PublishedState& s) override;

 private:
  std::FILE* out_;
};

}  // namespace uavtrack::pipeline
