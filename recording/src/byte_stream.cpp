#include "uavtrack/recording/byte_stream.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace uavtrack::recording {

std::size_t MemoryByteStream::read(std::span<std::uint8_t> out) {
  const std::uint64_t left = bytes_.size() - std::min<std::uint64_t>(at_, bytes_.size());
  const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(left, out.size()));
  std::copy_n(bytes_.begin() + static_cast<std::ptrdiff_t>(at_), n, out.begin());
  at_ += n;
  return n;
}

bool MemoryByteStream::skip(std::uint64_t n) {
  if (n > bytes_.size() - at_) {
    at_ = bytes_.size();
    return false;
  }
  at_ += n;
  return true;
}

bool MemoryByteStream::seek(std::uint64_t at) {
  if (at > bytes_.size()) return false;
  at_ = at;
  return true;
}

FileByteStream::FileByteStream(const std::string& path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (f_ == nullptr) {
    error_ = path + ": cannot be opened (" + std::strerror(errno) + ")";
    return;
  }
  // A large buffer: the parsers read many small fields.
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
  if (std::fseek(f_, 0, SEEK_END) == 0) {
    const long end = std::ftell(f_);
    size_ = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  }
  std::fseek(f_, 0, SEEK_SET);
}

FileByteStream::~FileByteStream() {
  if (f_ != nullptr) std::fclose(f_);
}

std::size_t FileByteStream::read(std::span<std::uint8_t> out) {
  if (f_ == nullptr || out.empty()) return 0;
  const std::size_t n = std::fread(out.data(), 1, out.size(), f_);
  at_ += n;
  return n;
}

bool FileByteStream::skip(std::uint64_t n) {
  if (f_ == nullptr) return false;
  if (n > size_ - std::min(at_, size_)) {
    seek(size_);
    return false;
  }
  return seek(at_ + n);
}

bool FileByteStream::seek(std::uint64_t at) {
  if (f_ == nullptr || at > size_) return false;
  if (std::fseek(f_, static_cast<long>(at), SEEK_SET) != 0) return false;
  at_ = at;
  return true;
}

}  // namespace uavtrack::recording
