#pragma once
// The UDP sockets a process holds, as Linux lists them in /proc/PID/net/udp: local address and
// port, and the datagrams the kernel dropped because the socket's receive buffer was full. The
// daemon counts the drops of its LCM command socket this way (liblcm does not count them).

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace uavtrack::service {

struct UdpSocketInfo {
  std::uint32_t local_ip = 0;  // host order
  std::uint16_t local_port = 0;
  std::uint64_t drops = 0;
  std::uint64_t inode = 0;
};

// The IPv4 UDP sockets open in process `pid` (0: this process); nothing when /proc is not
// readable.
std::optional<std::vector<UdpSocketInfo>> udp_sockets_of(pid_t pid = 0);

// Drops summed over this process's UDP sockets bound to `port`; nothing when unknown.
std::optional<std::uint64_t> udp_drops_on_port(std::uint16_t port);

}  // namespace uavtrack::service
