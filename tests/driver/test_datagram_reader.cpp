#include <fcntl.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "loopback_udp.hpp"
#include "uavtrack/driver/detail/datagram_reader.hpp"

using uavtrack::driver::Endpoint;
using uavtrack::driver::detail::DatagramReader;
using uavtrack::driver::detail::OnDatagram;
using namespace std::chrono_literals;

namespace {
using uavtrack::test::LoopbackSocket;
using uavtrack::test::realtime_now_ns;

// What the reader's thread handed on, for the test's thread to wait for.
struct Inbox {
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::vector<std::uint8_t>> payloads;
  std::vector<Endpoint> from;
  std::vector<std::thread::id> threads;
  std::vector<std::int64_t> received_ns;  // the kernel's receipt
  std::vector<std::int64_t> handed_ns;    // the hand-on, same clock

  OnDatagram sink() {
    return [this](std::span<const std::uint8_t> d, const Endpoint& e, std::int64_t t) {
      const std::lock_guard lock(m);
      payloads.emplace_back(d.begin(), d.end());
      from.push_back(e);
      threads.push_back(std::this_thread::get_id());
      received_ns.push_back(t);
      handed_ns.push_back(realtime_now_ns());
      cv.notify_all();
    };
  }
  bool wait_for(std::size_t n) {
    std::unique_lock lock(m);
    return cv.wait_for(lock, 5s, [&] { return payloads.size() >= n; });
  }
};
}  // namespace

TEST_CASE("the reader hands on every datagram, in order, with its sender, from its own thread") {
  LoopbackSocket rx, tx;
  const std::uint16_t rx_port = rx.port;
  Inbox inbox;
  DatagramReader reader(rx.release(), inbox.sink());
  reader.start();
  constexpr std::size_t kCount = 200;  // more than a batch, sent in bursts and one at a time
  for (std::size_t i = 0; i < kCount; ++i) {
    tx.send_to(rx_port, std::vector<std::uint8_t>(50 + i, static_cast<std::uint8_t>(i)));
    if (i % 40 == 0) std::this_thread::sleep_for(2ms);
  }
  REQUIRE(inbox.wait_for(kCount));
  reader.stop();
  const std::lock_guard lock(inbox.m);
  REQUIRE(inbox.payloads.size() == kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    REQUIRE(inbox.payloads[i].size() == 50 + i);
    CHECK(inbox.payloads[i].front() == static_cast<std::uint8_t>(i));
    CHECK(inbox.from[i] == Endpoint{{127, 0, 0, 1}, tx.port});
    CHECK(inbox.threads[i] != std::this_thread::get_id());
    CHECK(inbox.received_ns[i] > 0);  // the reader asks for receipt times
  }
}

TEST_CASE("a reader told to keep quiet sleeps, then hands on what came meanwhile, with receipts") {
  LoopbackSocket rx, tx;
  const std::uint16_t rx_port = rx.port;
  Inbox inbox;
  std::atomic<int> asked{0};
  std::atomic<bool> sent_all{false};
  // Quiet after the first read, then never again: 60 ms asked, kLongestQuiet (20 ms) slept. The
  // quiet begins once the five below are in the socket, however slow this machine is.
  DatagramReader reader(rx.release(), inbox.sink(), [&] {
    if (asked++ != 0) return std::chrono::nanoseconds(0);
    while (!sent_all.load()) std::this_thread::sleep_for(1ms);
    return std::chrono::nanoseconds(60ms);
  });
  reader.start();
  // The kernel turns receive stamps on in deferred work; until then a datagram is stamped when
  // read.
  std::this_thread::sleep_for(50ms);
  tx.send_to(rx_port, {0});
  REQUIRE(inbox.wait_for(1));
  for (std::uint8_t i = 1; i <= 5; ++i) tx.send_to(rx_port, {i});
  const std::int64_t sent = realtime_now_ns();
  sent_all = true;
  REQUIRE(inbox.wait_for(6));
  reader.stop();
  const std::lock_guard lock(inbox.m);
  REQUIRE(inbox.payloads.size() == 6);
  for (std::size_t i = 1; i < 6; ++i) {
    CHECK(inbox.payloads[i] == std::vector<std::uint8_t>{static_cast<std::uint8_t>(i)});
    CHECK(inbox.received_ns[i] <= sent);             // received as sent ...
    CHECK(inbox.handed_ns[i] - sent >= 19'000'000);  // ... handed on after the quiet
  }
  CHECK(asked.load() >= 1);  // and once more after the five, unless stop() came first
}

TEST_CASE("stopping a reader blocked on a silent socket returns without waiting out its bound") {
  LoopbackSocket rx;
  Inbox inbox;
  DatagramReader reader(rx.release(), inbox.sink());
  reader.start();
  std::this_thread::sleep_for(20ms);  // the thread is in its wait
  const auto t0 = std::chrono::steady_clock::now();
  reader.stop();
  const auto took = std::chrono::steady_clock::now() - t0;
  CHECK(took < 150ms);  // the shutdown woke it; the 200 ms receive bound did not
  CHECK(inbox.payloads.empty());
  reader.stop();  // again: nothing left to do
}

TEST_CASE("a reader never started closes its socket on stop") {
  LoopbackSocket socket;
  const int rx = socket.release();
  {
    Inbox inbox;
    DatagramReader reader(rx, inbox.sink());
  }
  CHECK(::fcntl(rx, F_GETFD) == -1);  // closed by the destructor
}
