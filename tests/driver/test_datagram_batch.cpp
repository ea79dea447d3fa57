#include <sys/socket.h>
#include <sys/time.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "loopback_udp.hpp"
#include "uavtrack/driver/detail/datagram_batch.hpp"

using uavtrack::driver::Endpoint;
using uavtrack::driver::detail::DatagramBatch;
using uavtrack::driver::detail::OnDatagram;
using uavtrack::driver::detail::stamp_receipts;

namespace {
using uavtrack::test::LoopbackSocket;
using uavtrack::test::realtime_now_ns;

struct Received {
  std::vector<std::vector<std::uint8_t>> payloads;
  std::vector<Endpoint> from;
  std::vector<std::int64_t> received_ns;
  OnDatagram keep() {
    return [this](std::span<const std::uint8_t> d, const Endpoint& e, std::int64_t t) {
      payloads.emplace_back(d.begin(), d.end());
      from.push_back(e);
      received_ns.push_back(t);
    };
  }
};

std::size_t drain(DatagramBatch& batch, const LoopbackSocket& s, Received& r) {
  return batch.drain(s.fd, r.keep());
}

}  // namespace

TEST_CASE("an empty socket gives no datagram and does not block") {
  LoopbackSocket rx;
  DatagramBatch batch;
  Received r;
  CHECK(drain(batch, rx, r) == 0);
  CHECK(r.payloads.empty());
}

TEST_CASE("every waiting datagram is read, in order, over several batches, with its sender") {
  LoopbackSocket rx, tx;
  const std::size_t n = 3 * DatagramBatch::kBatch + 5;  // three full batches and a part
  for (std::size_t i = 0; i < n; ++i)
    tx.send_to(rx, std::vector<std::uint8_t>(100 + i, static_cast<std::uint8_t>(i)));
  DatagramBatch batch;
  Received r;
  REQUIRE(drain(batch, rx, r) == n);
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(r.payloads[i].size() == 100 + i);
    CHECK(r.payloads[i].front() == static_cast<std::uint8_t>(i));
    CHECK(r.payloads[i].back() == static_cast<std::uint8_t>(i));
    CHECK(r.from[i] == Endpoint{{127, 0, 0, 1}, tx.port});
  }
  CHECK(drain(batch, rx, r) == 0);  // and nothing is left
}

TEST_CASE("a datagram longer than the buffer arrives cut, and the next one whole") {
  LoopbackSocket rx, tx;
  tx.send_to(rx, std::vector<std::uint8_t>(DatagramBatch::kMaxDatagram + 500, 7));
  tx.send_to(rx, std::vector<std::uint8_t>(10, 8));
  DatagramBatch batch;
  Received r;
  REQUIRE(drain(batch, rx, r) == 2);
  CHECK(r.payloads[0].size() == DatagramBatch::kMaxDatagram);
  CHECK(r.payloads[1] == std::vector<std::uint8_t>(10, 8));
}

TEST_CASE("a wait takes the first datagram and those waiting behind it, up to a batch") {
  LoopbackSocket rx, tx;
  const std::size_t n = DatagramBatch::kBatch + 3;
  for (std::size_t i = 0; i < n; ++i)
    tx.send_to(rx, std::vector<std::uint8_t>(20, static_cast<std::uint8_t>(i)));
  DatagramBatch batch;
  Received r;
  CHECK(batch.wait(rx.fd, r.keep()) == DatagramBatch::kBatch);
  CHECK(batch.wait(rx.fd, r.keep()) == 3);
  REQUIRE(r.payloads.size() == n);
  for (std::size_t i = 0; i < n; ++i) CHECK(r.payloads[i].front() == static_cast<std::uint8_t>(i));
}

TEST_CASE("a wait on a silent socket ends at its receive timeout with none") {
  LoopbackSocket rx;
  const timeval bound{0, 20'000};
  REQUIRE(::setsockopt(rx.fd, SOL_SOCKET, SO_RCVTIMEO, &bound, sizeof bound) == 0);
  DatagramBatch batch;
  Received r;
  CHECK(batch.wait(rx.fd, r.keep()) == 0);
  CHECK(r.payloads.empty());
}

TEST_CASE("a stamped socket gives each datagram the time the kernel received it, an unstamped 0") {
  LoopbackSocket stamped, plain, tx;
  REQUIRE(stamp_receipts(stamped.fd));
  // The kernel turns receive stamps on in deferred work when the first socket asks; until then
  // a datagram is stamped when read.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::int64_t before = realtime_now_ns();
  tx.send_to(stamped, std::vector<std::uint8_t>(30, 1));
  tx.send_to(plain, std::vector<std::uint8_t>(30, 2));
  const std::int64_t sent = realtime_now_ns();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // read well after the receipt
  DatagramBatch batch;
  Received r, q;
  REQUIRE(drain(batch, stamped, r) == 1);
  REQUIRE(drain(batch, plain, q) == 1);
  CHECK(r.received_ns[0] >= before);
  CHECK(r.received_ns[0] <= sent);  // not the time of the read, 30 ms later
  CHECK(q.received_ns[0] == 0);
}
