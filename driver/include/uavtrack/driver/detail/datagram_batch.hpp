#pragma once
// Reads the datagrams waiting on a UDP socket, up to kBatch per system call (recvmmsg), so a
// burst costs one wake-up and one read instead of two reads per datagram.

#include <netinet/in.h>
#include <sys/socket.h>

#include <array>
#include <cstdint>
#include <functional>
#include <span>

#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::detail {

class DatagramBatch {
 public:
  static constexpr std::size_t kBatch = 16;
  static constexpr std::size_t kMaxDatagram = 2048;  // a Horizon packet is at most 1,362 bytes

  DatagramBatch();

  // Calls on_datagram for each datagram until the socket has none left. A datagram longer than
  // kMaxDatagram arrives cut to that length (the decoder rejects it). Returns the datagrams read.
  std::size_t drain(
      int fd,
      const std::function<void(std::span<const std::uint8_t>, const Endpoint&)>& on_datagram);

  // On a blocking socket: waits for a datagram, then reads it and those waiting behind it (up to
  // kBatch) in the same call. Returns the datagrams read; 0 when the wait ended without one (the
  // socket's receive timeout, a shutdown, an error).
  std::size_t wait(
      int fd,
      const std::function<void(std::span<const std::uint8_t>, const Endpoint&)>& on_datagram);

 private:
  // One recvmmsg with flags; calls on_datagram for each datagram read. Returns its result.
  int read_once(
      int fd, int flags,
      const std::function<void(std::span<const std::uint8_t>, const Endpoint&)>& on_datagram);

  std::array<std::array<std::uint8_t, kMaxDatagram>, kBatch> buffers_{};
  std::array<iovec, kBatch> iov_{};
  std::array<sockaddr_in, kBatch> from_{};
  std::array<mmsghdr, kBatch> headers_{};
};

}  // namespace uavtrack::driver::detail
