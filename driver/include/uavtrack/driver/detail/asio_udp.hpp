#pragma once
// Conversions between Boost.Asio UDP endpoints and protocol endpoints, and a DatagramSink that
// sends from an Asio socket. For the socket layers of the session and the emulator only.

#include <boost/asio/ip/udp.hpp>
#include <cstdint>
#include <span>
#include <string>

#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::detail {

inline Endpoint from_asio(const boost::asio::ip::udp::endpoint& ep) {
  Endpoint out;
  if (ep.address().is_v4()) out.ip = ep.address().to_v4().to_bytes();
  out.port = ep.port();
  return out;
}

inline boost::asio::ip::udp::endpoint to_asio(const Endpoint& ep) {
  return {boost::asio::ip::address_v4(ep.ip), ep.port};
}

// Parses a dotted IPv4 address; throws std::invalid_argument naming `what` if it is not one.
boost::asio::ip::address_v4 parse_address(const std::string& text, const char* what);

// Opens an IPv4 UDP socket and binds it (port 0: ephemeral); throws std::system_error on failure.
// reuse_address applies to fixed ports only.
void open_and_bind(boost::asio::ip::udp::socket& socket, const boost::asio::ip::address_v4& address,
                   std::uint16_t port, bool reuse_address);

// Sends from a socket; counts the sends that failed (UDP: nothing else to do about them).
class SocketSink final : public DatagramSink {
 public:
  explicit SocketSink(boost::asio::ip::udp::socket& socket) : socket_(socket) {}
  void send(const Endpoint& to, std::span<const std::uint8_t> datagram) override {
    boost::system::error_code ec;
    socket_.send_to(boost::asio::buffer(datagram.data(), datagram.size()), to_asio(to), 0, ec);
    if (ec) ++errors_;
  }
  [[nodiscard]] std::uint64_t errors() const { return errors_; }

 private:
  boost::asio::ip::udp::socket& socket_;
  std::uint64_t errors_ = 0;
};

}  // namespace uavtrack::driver::detail
