#pragma once
// A thread of its own blocked on one UDP socket, handing every datagram to a callback. A wake-up
// costs one system call (recvmmsg waits for the first datagram and takes those behind it), where a
// reactor pays three: the wait, the read and re-arming the socket. For the device's data socket,
// which gets a datagram every 0.4 ms.

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <thread>

#include "uavtrack/driver/detail/datagram_batch.hpp"
#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::detail {

class DatagramReader {
 public:
  using OnDatagram = std::function<void(std::span<const std::uint8_t>, const Endpoint&)>;

  // Takes fd, a bound UDP socket, and makes it blocking; on_datagram runs on the reader's thread.
  DatagramReader(int fd, OnDatagram on_datagram);
  ~DatagramReader();
  DatagramReader(const DatagramReader&) = delete;
  DatagramReader& operator=(const DatagramReader&) = delete;

  // Starts the thread. Idempotent.
  void start();
  // Wakes the thread (shutting the socket for reading), joins it and closes the socket; datagrams
  // still waiting are not handed on. Idempotent.
  void stop();

 private:
  void run();

  int fd_;
  OnDatagram on_datagram_;
  DatagramBatch batch_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  bool closed_ = false;
};

}  // namespace uavtrack::driver::detail
