#include "uavtrack/driver/rotating_pcap_writer.hpp"

#include <cstdio>

namespace uavtrack::driver {

RotatingPcapWriter::RotatingPcapWriter(std::string path, RotationPolicy policy)
    : path_(std::move(path)), policy_(policy) {
  open_next();
}

std::string RotatingPcapWriter::name(std::uint64_t index) const {
  if (policy_.max_bytes == 0 && policy_.max_age_ns == 0) return path_;
  std::string base = path_, ext;
  const auto dot = path_.rfind('.');
  if (dot != std::string::npos && path_.find('/', dot) == std::string::npos) {
    base = path_.substr(0, dot);
    ext = path_.substr(dot);
  }
  char n[16];
  std::snprintf(n, sizeof n, "-%04llu", static_cast<unsigned long long>(index));
  return base + n + ext;
}

bool RotatingPcapWriter::open_next() {
  if (writer_ && !close()) return false;
  current_ = name(files_);
  writer_ = std::make_unique<PcapWriter>(current_);
  opened_ns_ = -1;
  if (!writer_->ok()) {
    error_ = writer_->error();
    return false;
  }
  ++files_;
  return true;
}

bool RotatingPcapWriter::write(std::int64_t t_ns, const UdpDatagram& d) {
  if (!ok()) return false;
  const bool too_big =
      policy_.max_bytes > 0 && writer_->records() > 0 &&
      writer_->bytes_written() + 16 + kUdpFrameOverhead + d.payload.size() > policy_.max_bytes;
  const bool too_old =
      policy_.max_age_ns > 0 && opened_ns_ >= 0 && t_ns - opened_ns_ >= policy_.max_age_ns;
  if ((too_big || too_old) && !open_next()) return false;
  if (opened_ns_ < 0) opened_ns_ = t_ns;
  const std::uint64_t before = writer_->records();
  const bool written = writer_->write(t_ns, d);
  // After a failure the file keeps fewer records than were written to it.
  records_ = records_ - before + writer_->records();
  if (!written && writer_->failed()) error_ = writer_->error();
  return written;
}

bool RotatingPcapWriter::flush() {
  if (!writer_) return false;
  const std::uint64_t before = writer_->records();
  const bool ok = writer_->flush();
  records_ = records_ - before + writer_->records();
  if (!ok && writer_->failed()) error_ = writer_->error();
  return ok;
}

bool RotatingPcapWriter::close() {
  if (!writer_) return error_.empty();
  const std::uint64_t before = writer_->records();
  const bool ok = writer_->close();
  records_ = records_ - before + writer_->records();
  if (!ok) error_ = writer_->error();
  return ok && error_.empty();
}

}  // namespace uavtrack::driver
