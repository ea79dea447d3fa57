#pragma once
// A Livox Viewer .lvx file as a recorded source: the SDK data packets of its first device (the
// packets of other devices are counted, not tracked: each device has its own frame).

#include <memory>

#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/lvx_reader.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::recording {

class LvxRecording final : public RecordedSource {
 public:
  explicit LvxRecording(const std::string& path);
  // Opening problems: the file or its headers.
  bool ok() const { return error_.empty(); }
  bool cannot_open() const { return !file_.ok(); }

  RecordingKind kind() const override { return RecordingKind::lvx; }
  bool next(RecordedItem& item) override;
  const std::string& error() const override { return error_; }
  double progress() const override { return reader_.progress(); }
  std::string describe() const override;

  const LvxHeader& header() const { return reader_.header(); }

 private:
  FileByteStream file_;
  LvxReader reader_;
  std::string error_;
  std::uint8_t device_ = 0;
  std::uint64_t used_ = 0, other_device_ = 0;
};

}  // namespace uavtrack::recording
