#pragma once
// Reads the datagrams waiting on a UDP socket, up to kBatch per system call (recvmmsg), so a
// burst costs one wake-up and one read instead of two reads per datagram. Each datagram comes
// with the time the kernel received it (SO_TIMESTAMPNS), which a read put off does not change.

#include <netinet/in.h>
#include <sys/socket.h>

#include <array>
#include <cstdint>
#include <functional>
#include <span>

#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::detail {

// A datagram, its sender, and when the kernel received it (CLOCK_REALTIME; 0: not stamped).
using OnDatagram =
    std::function<void(std::span<const std::uint8_t>, const Endpoint&, std::int64_t received_ns)>;

// Asks the kernel to stamp each datagram fd receives (SO_TIMESTAMPNS); false if it refuses.
bool stamp_receipts(int fd);

class DatagramBatch {
 public:
  static constexpr std::size_t kBatch = 16;
  static constexpr std::size_t kMaxDatagram = 2048;  // a Horizon packet is at most 1,362 bytes

  DatagramBatch();

  // Calls on_datagram for each datagram until the socket has none left. A datagram longer than
  // kMaxDatagram arrives cut to that length (the decoder rejects it). Returns the datagrams read.
  std::size_t drain(int fd, const OnDatagram& on_datagram);

  // On a blocking socket: waits for a datagram, then reads it and those waiting behind it (up to
  // kBatch) in the same call. Returns the datagrams read; 0 when the wait ended without one (the
  // socket's receive timeout, a shutdown, an error).
  std::size_t wait(int fd, const OnDatagram& on_datagram);

 private:
  // One recvmmsg with flags; calls on_datagram for each datagram read. Returns its result.
  int read_once(int fd, int flags, const OnDatagram& on_datagram);

  std::array<std::array<std::uint8_t, kMaxDatagram>, kBatch> buffers_{};
  std::array<iovec, kBatch> iov_{};
  std::array<sockaddr_in, kBatch> from_{};
  std::array<mmsghdr, kBatch> headers_{};
  // Room for one SCM_TIMESTAMPNS message per datagram (a cmsghdr and a timespec, aligned).
  static constexpr std::size_t kControl = 64;
  std::array<std::array<std::uint64_t, kControl / 8>, kBatch> control_{};
};

}  // namespace uavtrack::driver::detail
