#include "uavtrack/driver/detail/datagram_reader.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <utility>

namespace uavtrack::driver::detail {

DatagramReader::DatagramReader(int fd, OnDatagram on_datagram, QuietFor quiet_for)
    : fd_(fd), on_datagram_(std::move(on_datagram)), quiet_for_(std::move(quiet_for)) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  // A bound on the wait, should a shutdown not wake it: stop() then takes at most this long.
  const timeval bound{0, 200'000};
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &bound, sizeof bound);
  stamp_receipts(fd_);  // without, datagrams come with 0 and the caller uses its own clock
}

DatagramReader::~DatagramReader() { stop(); }

void DatagramReader::start() {
  if (thread_.joinable() || closed_) return;
  thread_ = std::thread([this] { run(); });
}

void DatagramReader::stop() {
  if (closed_) return;
  closed_ = true;
  stopping_.store(true);
  ::shutdown(fd_, SHUT_RD);  // a blocked read returns at once (the error of an unbound peer aside)
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
}

void DatagramReader::run() {
  const OnDatagram forward = [this](std::span<const std::uint8_t> datagram, const Endpoint& from,
                                    std::int64_t received_ns) {
    if (!stopping_.load(std::memory_order_relaxed)) on_datagram_(datagram, from, received_ns);
  };
  while (!stopping_.load(std::memory_order_relaxed)) {
    const std::size_t n = batch_.wait(fd_, forward);
    if (n == 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR &&
        !stopping_.load(std::memory_order_relaxed)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // a socket error: no busy loop
      continue;
    }
    if (n == DatagramBatch::kBatch) batch_.drain(fd_, forward);  // more were waiting
    if (n == 0 || !quiet_for_ || stopping_.load(std::memory_order_relaxed)) continue;
    const auto quiet = std::min<std::chrono::nanoseconds>(quiet_for_(), kLongestQuiet);
    if (quiet.count() > 0) std::this_thread::sleep_for(quiet);
  }
}

}  // namespace uavtrack::driver::detail
