#pragma once
// What the end-to-end tests of untrusted input share: a UAV hovering in a synthetic capture,
// `uavtrack emulate` streaming it in a loop and `uavtrack run` tracking it from its position, both
// real processes in a private network namespace, and the test's LCM link in the same namespace.
// Also: sending datagrams as someone else (a raw socket forges any source address and port), the
// emulator's data source port, and the fault counts the emulator prints when it stops.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/ip.h>
#include <netinet/udp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "daemon_lcm_link.hpp"
#include "daemon_process.hpp"
#include "daemon_test_config.hpp"
#include "synthetic_capture.hpp"
#include "temp_dir.hpp"
#include "uavtrack/driver/data_packet.hpp"
#include "udp_sockets.hpp"

namespace uavtrack::daemon_test {

inline const Eigen::Vector3d kHover(10.0, 2.0, 1.5);

class DaemonFlight {
 public:
  // name: of the scratch folder and namespace; run_args: after `run --config X` (e.g. --set
  // KEY=VALUE); emulate_args: after `emulate --capture X --loop`.
  DaemonFlight(const std::string& name, const std::vector<std::string>& run_args,
               const std::vector<std::string>& emulate_args)
      : dir_(name) {
    capture::SyntheticCaptureSpec spec;
    spec.stream.seed = 31;
    spec.trajectory = synthetic::straight(kHover, Eigen::Vector3d::Zero());
    spec.seconds = 3.0;
    REQUIRE(
        capture::write_synthetic_capture(spec, dir_.file("hover.pcap"), dir_.file("hover.tum")).ok);
    {
      std::ofstream cfg(dir_.file("uavtrack.yaml"));
      cfg << position_start_config(kHover);
    }
    ns_ = std::make_unique<PrivateNetns>(name + "-" + std::to_string(getpid()));
    REQUIRE(ns_->ok());
    link_ = std::make_unique<DaemonLcmLink>(kLcmUrl);
    REQUIRE(link_->good());
    std::vector<std::string> run{UAVTRACK_BINARY, "run", "--config", dir_.file("uavtrack.yaml")};
    run.insert(run.end(), run_args.begin(), run_args.end());
    daemon_ = std::make_unique<ChildProcess>(run, dir_.file("run.log"));
    std::vector<std::string> emulate{
        UAVTRACK_BINARY,        "emulate", "--capture", dir_.file("hover.pcap"), "--loop",
        "--broadcast-interval", "0.1"};
    emulate.insert(emulate.end(), emulate_args.begin(), emulate_args.end());
    emulator_ = std::make_unique<ChildProcess>(emulate, dir_.file("emulate.log"));
    REQUIRE(daemon_->started());
    REQUIRE(emulator_->started());
    logs_ = std::make_unique<LogsOnFailure>(
        std::vector<const ChildProcess*>{daemon_.get(), emulator_.get()});
  }
  ~DaemonFlight() {
    // Children first, while the namespace still exists.
    logs_.reset();
    emulator_.reset();
    daemon_.reset();
    link_.reset();
    ns_.reset();
  }

  DaemonLcmLink& link() { return *link_; }
  ChildProcess& daemon() { return *daemon_; }
  ChildProcess& emulator() { return *emulator_; }
  const TempDir& dir() const { return dir_; }

  // Pumps LCM until `n` states arrived after the last tracking one began a run of tracking states.
  bool until_tracking(std::size_t n, std::chrono::milliseconds timeout) {
    return link_->pump_until(
        [&] {
          const auto& s = link_->states;
          if (s.size() < n) return false;
          for (std::size_t i = s.size() - n; i < s.size(); ++i)
            if (s[i].status != track_state_t::STATUS_TRACKING) return false;
          return true;
        },
        timeout);
  }

  // Stops the emulator (SIGTERM) and returns what it says it sent, from its last line.
  struct EmulatorCounts {
    unsigned long long point_packets = 0, lost = 0, reordered = 0, duplicated = 0, corrupted = 0,
                       skipped = 0, imu = 0;
  };
  std::optional<EmulatorCounts> stop_emulator() {
    emulator_->signal(SIGTERM);
    if (!emulator_->wait_exit(std::chrono::seconds(3))) return std::nullopt;
    const std::string log = emulator_->log();
    const std::size_t at = log.rfind("emulator stopped:");
    if (at == std::string::npos) return std::nullopt;
    EmulatorCounts c;
    if (std::sscanf(log.c_str() + at,
                    "emulator stopped: point packets %llu, lost %llu, reordered %llu, duplicated "
                    "%llu, corrupted %llu, skipped %llu, imu %llu",
                    &c.point_packets, &c.lost, &c.reordered, &c.duplicated, &c.corrupted,
                    &c.skipped, &c.imu) != 7)
      return std::nullopt;
    return c;
  }

 private:
  TempDir dir_;
  std::unique_ptr<PrivateNetns> ns_;
  std::unique_ptr<DaemonLcmLink> link_;
  std::unique_ptr<ChildProcess> daemon_;
  std::unique_ptr<ChildProcess> emulator_;
  std::unique_ptr<LogsOnFailure> logs_;
};

// A full type-2 point packet stamped t_ns with its 96 points at p.
inline std::vector<std::uint8_t> point_packet_at(std::int64_t t_ns, const Eigen::Vector3d& p) {
  const core::Point point{
      static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), 50, 0, 0};
  const std::vector<core::Point> points(96, point);
  const auto header = driver::make_packet_header(driver::DataType::extended_cartesian,
                                                 driver::TimestampType::none, t_ns);
  REQUIRE(header);
  std::vector<std::uint8_t> out(driver::kMaxDataPacketSize);
  const auto n = driver::encode_point_packet(out, *header, points);
  REQUIRE(n);
  out.resize(*n);
  return out;
}

// The status's drop count for `reason`; -1 when the status does not list it.
inline std::int64_t drop_count(const tracker_status_t& s, const std::string& reason) {
  for (int i = 0; i < s.num_drop_reasons; ++i)
    if (s.drop_reason[static_cast<std::size_t>(i)] == reason)
      return s.drop_count[static_cast<std::size_t>(i)];
  return -1;
}

// The source port of the emulator's data (the socket on 127.0.0.1 other than its command port
// 65000), once the emulator has opened it.
inline std::optional<std::uint16_t> emulator_data_port(pid_t emulator) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (const auto sockets = service::udp_sockets_of(emulator)) {
      for (const auto& s : *sockets)
        if (s.local_ip == 0x7F000001 && s.local_port != 65000) return s.local_port;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::nullopt;
}

// Sends one UDP datagram that claims to come from src_ip:src_port (host order), as anyone with
// a raw socket on the path can. The UDP checksum is left out (0), which IPv4 allows.
inline bool send_as(std::uint32_t src_ip, std::uint16_t src_port, std::uint32_t dst_ip,
                    std::uint16_t dst_port, std::span<const std::uint8_t> payload) {
  const int fd = ::socket(AF_INET, SOCK_RAW | SOCK_CLOEXEC, IPPROTO_RAW);
  if (fd < 0) return false;
  std::vector<std::uint8_t> packet(sizeof(iphdr) + sizeof(udphdr) + payload.size());
  auto* ip = reinterpret_cast<iphdr*>(packet.data());
  ip->version = 4;
  ip->ihl = 5;
  ip->ttl = 64;
  ip->protocol = IPPROTO_UDP;
  ip->tot_len = htons(static_cast<std::uint16_t>(packet.size()));
  ip->saddr = htonl(src_ip);
  ip->daddr = htonl(dst_ip);
  auto* udp = reinterpret_cast<udphdr*>(packet.data() + sizeof(iphdr));
  udp->source = htons(src_port);
  udp->dest = htons(dst_port);
  udp->len = htons(static_cast<std::uint16_t>(sizeof(udphdr) + payload.size()));
  std::copy(payload.begin(), payload.end(), packet.begin() + sizeof(iphdr) + sizeof(udphdr));
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(dst_ip);
  const ssize_t n = ::sendto(fd, packet.data(), packet.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to), sizeof to);
  ::close(fd);
  return n == static_cast<ssize_t>(packet.size());
}

}  // namespace uavtrack::daemon_test
