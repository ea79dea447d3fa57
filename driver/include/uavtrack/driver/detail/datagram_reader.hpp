#pragma once
// A thread of its own blocked on one UDP socket, handing every datagram to a callback. A wake-up
// costs one system call (recvmmsg waits for the first datagram and takes those behind it), where a
// reactor pays three: the wait, the read and re-arming the socket. For the device's data socket,
// which gets a datagram every 0.4 ms.
//
// Waking once per datagram is most of what ingest costs. A caller that knows when the next
// datagram that matters is due (the one that closes a scan) says so with quiet_for: the reader
// then sleeps that long and takes what came meanwhile in one read. The kernel's receipt times
// come with each datagram, so nothing downstream sees the delay as the datagrams' own.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <thread>

#include "uavtrack/driver/detail/datagram_batch.hpp"
#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::detail {

class DatagramReader {
 public:
  // Asked after each read that handed datagrams on: how long the next ones may wait in the socket
  // (zero or less: none). At most kLongestQuiet is slept.
  using QuietFor = std::function<std::chrono::nanoseconds()>;
  static constexpr std::chrono::milliseconds kLongestQuiet{20};

  // Takes fd, a bound UDP socket: makes it blocking and asks for receipt times. on_datagram and
  // quiet_for (may be empty: never sleep) run on the reader's thread.
  DatagramReader(int fd, OnDatagram on_datagram, QuietFor quiet_for = {});
  ~DatagramReader();
  DatagramReader(const DatagramReader&) = delete;
  DatagramReader& operator=(const DatagramReader&) = delete;

  // Starts the thread. Idempotent.
  void start();
  // Wakes the thread (shutting the socket for reading), joins it and closes the socket; datagrams
  // still waiting are not handed on. A sleep in progress is waited out. Idempotent.
  void stop();

 private:
  void run();

  int fd_;
  OnDatagram on_datagram_;
  QuietFor quiet_for_;
  DatagramBatch batch_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  bool closed_ = false;
};

}  // namespace uavtrack::driver::detail
