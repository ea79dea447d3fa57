// Real UDP multicast LCM between two threads, inside a network namespace this test makes
// (lo up, 224.0.0.0/4 routed to lo): multicast never touches the host's own interfaces.

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <thread>

#include "lcm_publishers.hpp"
#include "lcm_test_support.hpp"
#include "state_message.hpp"

namespace {

int run(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

class Namespace {
 public:
  explicit Namespace(std::string name) : name_(std::move(name)) {
    run("ip netns del " + name_);  // a leftover of an interrupted run
    ok_ = run("ip netns add " + name_) == 0 && run("ip -n " + name_ + " link set lo up") == 0 &&
          run("ip -n " + name_ + " route add 224.0.0.0/4 dev lo") == 0;
  }
  ~Namespace() { run("ip netns del " + name_); }
  Namespace(const Namespace&) = delete;
  Namespace& operator=(const Namespace&) = delete;
  bool ok() const { return ok_; }
  const std::string& name() const { return name_; }

  // Moves the calling thread (only) into the namespace.
  bool enter() const {
    const std::string path = "/run/netns/" + name_;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = ::setns(fd, CLONE_NEWNET) == 0;
    ::close(fd);
    return ok;
  }

 private:
  std::string name_;
  bool ok_ = false;
};

}  // namespace

TEST_CASE("a state published over udpm is received by another thread in a private namespace") {
  if (geteuid() != 0 || run("command -v ip") != 0) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  const Namespace ns("uavtrack-lcm-test-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  const std::string url = "udpm://239.255.76.67:7667?ttl=0";

  // Both threads live in the namespace; the test's own thread stays outside.
  bool receiver_good = false;
  bool publisher_good = false;
  bool received = false;
  uavtrack::track_state_t got{};
  std::atomic<bool> receiver_ready{false};
  std::atomic<bool> receiver_done{false};

  std::thread receiver([&] {
    if (!ns.enter()) {
      receiver_ready = true;
      receiver_done = true;
      return;
    }
    lcm::LCM lcm(url);
    receiver_good = lcm.good();
    if (!receiver_good) {
      receiver_ready = true;
      receiver_done = true;
      return;
    }
    uavtrack::lcm_test::Collector<uavtrack::track_state_t> rx(lcm, "UAVTRACK_STATE");
    receiver_ready = true;
    received = rx.wait_for(1, std::chrono::seconds(5));
    if (received) got = rx.messages.front();
    receiver_done = true;
  });

  std::thread publisher([&] {
    while (!receiver_ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!ns.enter()) return;
    lcm::LCM lcm(url);
    publisher_good = lcm.good();
    if (!publisher_good) return;
    uavtrack::lcm_io::LcmStatePublisher pub(lcm, "UAVTRACK_STATE");
    uavtrack::pipeline::PublishedState s;
    s.sequence = 7;
    s.state.t_ns = 123'456'789;
    s.state.status = uavtrack::core::TrackStatus::tracking;
    s.state.has_estimate = true;
    s.state.position = {4.0, 5.0, 6.0};
    s.latency_ns = 250'000;
    // Repeat until received: the first datagram may go out before the receiver's join settles.
    for (int i = 0; i < 100 && !receiver_done; ++i) {
      pub.on_state(s);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });

  publisher.join();
  receiver.join();
  REQUIRE(receiver_good);
  REQUIRE(publisher_good);
  REQUIRE(received);
  CHECK(got.sequence == 7);
  CHECK(got.t_ns == 123'456'789);
  CHECK(got.status == uavtrack::track_state_t::STATUS_TRACKING);
  CHECK(got.position[0] == 4.0);
  CHECK(got.position[2] == 6.0);
  CHECK(got.latency_ns == 250'000);
}
