#include "uavtrack/driver/detail/datagram_reader.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <utility>

namespace uavtrack::driver::detail {

DatagramReader::DatagramReader(int fd, OnDatagram on_datagram)
    : fd_(fd), on_datagram_(std::move(on_datagram)) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  // A bound on the wait, should a shutdown not wake it: stop() then takes at most this long.
  const timeval bound{0, 200'000};
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &bound, sizeof bound);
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
  const OnDatagram forward = [this](std::span<const std::uint8_t> datagram, const Endpoint& from) {
    if (!stopping_.load(std::memory_order_relaxed)) on_datagram_(datagram, from);
  };
  while (!stopping_.load(std::memory_order_relaxed)) batch_.wait(fd_, forward);
}

}  // namespace uavtrack::driver::detail
