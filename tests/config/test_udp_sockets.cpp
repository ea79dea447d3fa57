#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <vector>

#include "udp_sockets.hpp"

using namespace uavtrack::service;

namespace {
// A UDP socket on 127.0.0.1 with a small receive buffer; closed by the destructor.
struct LoopbackSocket {
  LoopbackSocket() {
    fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    const int small = 4096;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    address = a;
    port = ntohs(a.sin_port);
  }
  ~LoopbackSocket() { ::close(fd); }
  int fd = -1;
  sockaddr_in address{};
  std::uint16_t port = 0;
};
}  // namespace

TEST_CASE("this process's UDP sockets are listed with their address and port") {
  const LoopbackSocket s;
  REQUIRE(s.port != 0);
  const auto sockets = udp_sockets_of();
  REQUIRE(sockets.has_value());
  bool found = false;
  for (const auto& info : *sockets) {
    if (info.local_port != s.port) continue;
    found = true;
    CHECK(info.local_ip == 0x7F000001);
    CHECK(info.drops == 0);
  }
  CHECK(found);
}

TEST_CASE("the datagrams a full receive buffer dropped are counted") {
  const LoopbackSocket s;
  const int sender = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  const std::vector<char> payload(1000, 'x');
  constexpr int kSent = 200;
  for (int i = 0; i < kSent; ++i)
    ::sendto(sender, payload.data(), payload.size(), 0,
             reinterpret_cast<const sockaddr*>(&s.address), sizeof s.address);
  ::close(sender);
  int received = 0;
  std::vector<char> buf(2048);
  while (::recv(s.fd, buf.data(), buf.size(), MSG_DONTWAIT) > 0) ++received;
  const auto drops = udp_drops_on_port(s.port);
  REQUIRE(drops.has_value());
  CHECK(*drops > 0);
  CHECK(*drops + static_cast<std::uint64_t>(received) == kSent);
}
