#include "udp_sockets.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>

namespace uavtrack::service {

namespace {

// Inodes of the sockets among the process's open files.
std::optional<std::set<std::uint64_t>> socket_inodes(const std::string& proc) {
  DIR* dir = ::opendir((proc + "/fd").c_str());
  if (dir == nullptr) return std::nullopt;
  std::set<std::uint64_t> inodes;
  while (const dirent* e = ::readdir(dir)) {
    char target[64] = {};
    const std::string link = proc + "/fd/" + e->d_name;
    const ssize_t n = ::readlink(link.c_str(), target, sizeof target - 1);
    std::uint64_t inode = 0;
    if (n > 0 && std::sscanf(target, "socket:[%" SCNu64 "]", &inode) == 1) inodes.insert(inode);
  }
  ::closedir(dir);
  return inodes;
}

}  // namespace

std::optional<std::vector<UdpSocketInfo>> udp_sockets_of(pid_t pid) {
  const std::string proc = pid == 0 ? "/proc/self" : "/proc/" + std::to_string(pid);
  const auto inodes = socket_inodes(proc);
  if (!inodes) return std::nullopt;
  std::FILE* table = std::fopen((proc + "/net/udp").c_str(), "r");
  if (table == nullptr) return std::nullopt;
  std::vector<UdpSocketInfo> out;
  char line[512];
  bool header = true;
  while (std::fgets(line, sizeof line, table) != nullptr) {
    if (header) {
      header = false;
      continue;
    }
    // sl local rem st tx:rx tr:when retrnsmt uid timeout inode ref pointer drops
    unsigned ip = 0, port = 0;
    std::uint64_t inode = 0, drops = 0;
    if (std::sscanf(line,
                    " %*u: %8X:%4X %*X:%*X %*X %*X:%*X %*X:%*X %*X %*u %*u %" SCNu64
                    " %*u %*x %" SCNu64,
                    &ip, &port, &inode, &drops) != 4)
      continue;
    if (inodes->count(inode) == 0) continue;
    // The kernel prints the address's network-order word as a host integer.
    out.push_back({ntohl(ip), static_cast<std::uint16_t>(port), drops, inode});
  }
  std::fclose(table);
  return out;
}

std::optional<std::uint64_t> udp_drops_on_port(std::uint16_t port) {
  const auto sockets = udp_sockets_of();
  if (!sockets) return std::nullopt;
  std::uint64_t drops = 0;
  for (const auto& s : *sockets)
    if (s.local_port == port) drops += s.drops;
  return drops;
}

}  // namespace uavtrack::service
