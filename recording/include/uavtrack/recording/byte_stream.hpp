#pragma once
// A readable stream of bytes with a position: the container parsers read through it, so that they
// run on a file or on bytes in memory alike (the tests hand them bytes they built).

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace uavtrack::recording {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Reads up to out.size() bytes; fewer only at the end of the stream (or on a read error).
  virtual std::size_t read(std::span<std::uint8_t> out) = 0;
  // Skips n bytes; false when the stream ends first.
  virtual bool skip(std::uint64_t n) = 0;
  // Moves to byte offset `at` from the start; false when it cannot.
  virtual bool seek(std::uint64_t at) = 0;
  virtual std::uint64_t offset() const = 0;
  virtual std::uint64_t size() const = 0;  // total length (what the file holds now)

  // Reads exactly out.size() bytes; false when the stream ends first.
  bool read_exact(std::span<std::uint8_t> out) { return read(out) == out.size(); }
};

class MemoryByteStream final : public ByteStream {
 public:
  explicit MemoryByteStream(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}
  std::size_t read(std::span<std::uint8_t> out) override;
  bool skip(std::uint64_t n) override;
  bool seek(std::uint64_t at) override;
  std::uint64_t offset() const override { return at_; }
  std::uint64_t size() const override { return bytes_.size(); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::uint64_t at_ = 0;
};

// A file read through stdio's buffer; error() names the file when it cannot be opened.
class FileByteStream final : public ByteStream {
 public:
  explicit FileByteStream(const std::string& path);
  ~FileByteStream() override;
  FileByteStream(const FileByteStream&) = delete;
  FileByteStream& operator=(const FileByteStream&) = delete;

  bool ok() const { return f_ != nullptr; }
  const std::string& error() const { return error_; }
  std::size_t read(std::span<std::uint8_t> out) override;
  bool skip(std::uint64_t n) override;
  bool seek(std::uint64_t at) override;
  std::uint64_t offset() const override { return at_; }
  std::uint64_t size() const override { return size_; }

 private:
  std::FILE* f_ = nullptr;
  std::uint64_t at_ = 0;
  std::uint64_t size_ = 0;
  std::string error_;
};

}  // namespace uavtrack::recording
