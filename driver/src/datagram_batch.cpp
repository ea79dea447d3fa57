#include "uavtrack/driver/detail/datagram_batch.hpp"

#include <arpa/inet.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace uavtrack::driver::detail {

bool stamp_receipts(int fd) {
  const int on = 1;
  return ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0;
}

namespace {
std::int64_t receipt_of(msghdr& h) {
  for (cmsghdr* c = CMSG_FIRSTHDR(&h); c != nullptr; c = CMSG_NXTHDR(&h, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    }
  }
  return 0;
}
}  // namespace

DatagramBatch::DatagramBatch() {
  for (std::size_t i = 0; i < kBatch; ++i) {
    iov_[i] = iovec{buffers_[i].data(), kMaxDatagram};
    headers_[i].msg_hdr.msg_iov = &iov_[i];
    headers_[i].msg_hdr.msg_iovlen = 1;
  }
}

int DatagramBatch::read_once(int fd, int flags, const OnDatagram& on_datagram) {
  for (std::size_t i = 0; i < kBatch; ++i) {  // recvmmsg overwrites the lengths
    headers_[i].msg_hdr.msg_name = &from_[i];
    headers_[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
    headers_[i].msg_hdr.msg_control = control_[i].data();
    headers_[i].msg_hdr.msg_controllen = kControl;
  }
  const int n = ::recvmmsg(fd, headers_.data(), kBatch, flags, nullptr);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Endpoint from;
    if (headers_[k].msg_hdr.msg_namelen >= sizeof(sockaddr_in) && from_[k].sin_family == AF_INET) {
      const std::uint32_t ip = ntohl(from_[k].sin_addr.s_addr);
      from.ip = {static_cast<std::uint8_t>(ip >> 24), static_cast<std::uint8_t>(ip >> 16),
                 static_cast<std::uint8_t>(ip >> 8), static_cast<std::uint8_t>(ip)};
      from.port = ntohs(from_[k].sin_port);
    }
    on_datagram(std::span<const std::uint8_t>(buffers_[k].data(), headers_[k].msg_len), from,
                receipt_of(headers_[k].msg_hdr));
  }
  return n;
}

std::size_t DatagramBatch::drain(int fd, const OnDatagram& on_datagram) {
  std::size_t total = 0;
  for (;;) {
    const int n = read_once(fd, MSG_DONTWAIT, on_datagram);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return total;  // EAGAIN: empty; other errors show again on the next wait
    total += static_cast<std::size_t>(n);
    if (static_cast<std::size_t>(n) < kBatch) return total;  // fewer than asked: none left
  }
}

std::size_t DatagramBatch::wait(int fd, const OnDatagram& on_datagram) {
  // MSG_WAITFORONE: block for the first datagram only, then take what is already there.
  const int n = read_once(fd, MSG_WAITFORONE, on_datagram);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

}  // namespace uavtrack::driver::detail
