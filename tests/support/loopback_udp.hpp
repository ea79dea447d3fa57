#pragma once
// A UDP socket bound to 127.0.0.1 on a port the kernel picks, for tests of the socket readers,
// and the host's CLOCK_REALTIME, the clock of the kernel's receipt stamps.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

namespace uavtrack::test {

struct LoopbackSocket {
  int fd = -1;
  std::uint16_t port = 0;
  LoopbackSocket() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    REQUIRE(fd >= 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t n = sizeof a;
    REQUIRE(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0);
    port = ntohs(a.sin_port);
  }
  ~LoopbackSocket() {
    if (fd >= 0) ::close(fd);
  }
  LoopbackSocket(const LoopbackSocket&) = delete;
  LoopbackSocket& operator=(const LoopbackSocket&) = delete;
  // Hands the socket to an owner that closes it.
  int release() { return std::exchange(fd, -1); }
  void send_to(std::uint16_t to_port, const std::vector<std::uint8_t>& bytes) const {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(to_port);
    REQUIRE(::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&a),
                     sizeof a) == static_cast<ssize_t>(bytes.size()));
  }
  void send_to(const LoopbackSocket& to, const std::vector<std::uint8_t>& bytes) const {
    send_to(to.port, bytes);
  }
};

inline std::int64_t realtime_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace uavtrack::test
