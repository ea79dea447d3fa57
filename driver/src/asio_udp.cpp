#include "uavtrack/driver/detail/asio_udp.hpp"

#include <stdexcept>

namespace uavtrack::driver::detail {

boost::asio::ip::address_v4 parse_address(const std::string& text, const char* what) {
  const auto ip = parse_ipv4(text);
  if (!ip) throw std::invalid_argument(std::string(what) + ": not an IPv4 address: " + text);
  return boost::asio::ip::address_v4(*ip);
}

void open_and_bind(boost::asio::ip::udp::socket& socket, const boost::asio::ip::address_v4& address,
                   std::uint16_t port, bool reuse_address) {
  socket.open(boost::asio::ip::udp::v4());
  // Only for a fixed port: with SO_REUSEADDR, an ephemeral bind may be given a port that another
  // such socket already holds, and the two would share its datagrams.
  if (reuse_address && port != 0) {
    socket.set_option(boost::asio::socket_base::reuse_address(true));
  }
  socket.bind({address, port});
}

}  // namespace uavtrack::driver::detail
