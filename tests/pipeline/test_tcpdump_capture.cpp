// Captures written by the real tcpdump of datagrams sent over loopback replay to the same states
// as the same datagrams written by our own writer; editcap's pcapng of it too.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "replay.hpp"
#include "synthetic_capture.hpp"
#include "tcpdump.hpp"
#include "temp_dir.hpp"
#include "uavtrack/driver/pcap_writer.hpp"

using namespace uavtrack;

namespace {
int udp_socket(const char* ip, std::uint16_t port) {
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  inet_pton(AF_INET, ip, &a.sin_addr);
  REQUIRE(bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  return s;
}
}  // namespace

TEST_CASE("a capture by the real tcpdump replays to the same states as our own writer's") {
  TempDir dir("tcpdump");
  const auto port = static_cast<std::uint16_t>(40000 + ::getpid() % 20000);

  // One second of a 5 m/s circle, as datagrams.
  synthetic::StreamConfig stream;
  stream.seed = 9;
  stream.background_points = 2000;
  capture::SyntheticPacketStream packets(stream, synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0));
  std::vector<std::vector<std::uint8_t>> datagrams;
  for (int s = 0; s < 100; ++s) {
    REQUIRE(packets
                .next_scan([&](std::span<const std::uint8_t> p, core::TimeNs) {
                  datagrams.emplace_back(p.begin(), p.end());
                })
                .empty());
  }
  {
    driver::PcapWriter w(dir.file("ours.pcap"));
    std::int64_t t = 1'000'000'000;
    for (const auto& d : datagrams) w.write(t += 400'000, {0x7F000002, 0x7F000001, 60001, port, d});
  }

  const int receiver = udp_socket("127.0.0.1", port);
  const int sender = udp_socket("127.0.0.2", 0);
  int big = 8 << 20;
  setsockopt(receiver, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  {
    Tcpdump tcpdump(dir.file("tcpdump.pcap"), dir.file("tcpdump.log"), port);
    for (std::size_t i = 0; i < datagrams.size(); ++i) {
      const auto& d = datagrams[i];
      REQUIRE(sendto(sender, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to) ==
              static_cast<ssize_t>(d.size()));
      if (i % 25 == 24) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // 12.5k pkt/s
    }
    const int status = tcpdump.stop();
    INFO(slurp(dir.file("tcpdump.log")));
    CHECK(WIFEXITED(status));
    CHECK_THAT(slurp(dir.file("tcpdump.log")),
               Catch::Contains(std::to_string(datagrams.size()) + " packets captured"));
  }
  close(sender);
  close(receiver);
  const std::string ng =
      "editcap -F pcapng '" + dir.file("tcpdump.pcap") + "' '" + dir.file("tcpdump.pcapng") + "'";
  REQUIRE(std::system(ng.c_str()) == 0);

  const auto replay_to = [&](const std::string& capture, const std::string& out) {
    replay::ReplayRequest q;
    q.capture = capture;
    q.filter.data_port = port;
    q.filter.source_ip = driver::parse_ipv4_host_order("127.0.0.2");
    q.init = Eigen::Vector3d(14.0, 0.0, 1.5);
    q.out_tum = out;
    q.progress = false;
    return replay::run_replay(q);
  };
  const auto ours = replay_to(dir.file("ours.pcap"), dir.file("ours.tum"));
  const auto theirs = replay_to(dir.file("tcpdump.pcap"), dir.file("tcpdump.tum"));
  const auto theirs_ng = replay_to(dir.file("tcpdump.pcapng"), dir.file("tcpdump-ng.tum"));
  REQUIRE(ours.exit_code == 0);
  REQUIRE(theirs.exit_code == 0);
  REQUIRE(theirs_ng.exit_code == 0);
  CHECK(theirs.capture.datagrams == datagrams.size());
  CHECK(theirs.pipeline.decoder.packets + theirs.pipeline.decoder.time.unconfirmed ==
        datagrams.size());
  CHECK(ours.tum_lines == 100);
  CHECK(slurp(dir.file("tcpdump.tum")) == slurp(dir.file("ours.tum")));
  CHECK(slurp(dir.file("tcpdump-ng.tum")) == slurp(dir.file("ours.tum")));
}
