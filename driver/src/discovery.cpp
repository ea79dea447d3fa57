#include "uavtrack/driver/discovery.hpp"

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "uavtrack/driver/detail/asio_udp.hpp"

namespace uavtrack::driver {

namespace asio = boost::asio;
using udp = asio::ip::udp;

bool DiscoveryList::add(const Endpoint& from, std::span<const std::uint8_t> datagram) {
  const auto frame = decode_control_frame(datagram);
  if (!frame) {
    ++ignored_;
    return false;
  }
  const auto message = decode_as<BroadcastMessage>(*frame);
  if (!message) {
    ++ignored_;
    return false;
  }
  const std::string_view code = message->code();
  for (auto& d : devices_) {
    if (d.broadcast_code == code && d.from.ip == from.ip) {
      ++d.broadcasts;
      d.from = from;
      d.type = message->device_type;
      return false;
    }
  }
  devices_.push_back({std::string(code), message->device_type, from, 1});
  return true;
}

struct Discoverer::Impl {
  asio::io_context io;
  udp::socket socket{io};
  std::array<std::uint8_t, 2048> buffer{};
  udp::endpoint from;
  DiscoveryList list;
  bool done = false;  // the listening time is over: no further reads

  void read() {
    socket.async_receive_from(
        asio::buffer(buffer), from, [this](boost::system::error_code ec, std::size_t n) {
          if (ec == asio::error::operation_aborted || done) return;
          if (!ec) {
            list.add(detail::from_asio(from), std::span<const std::uint8_t>(buffer.data(), n));
          }
          read();
        });
  }
};

Discoverer::Discoverer(const DiscoveryOptions& options) : impl_(std::make_unique<Impl>()) {
  detail::open_and_bind(impl_->socket, detail::parse_address(options.bind, "bind"), options.port,
                        true);
}

Discoverer::~Discoverer() = default;

std::uint16_t Discoverer::port() const { return impl_->socket.local_endpoint().port(); }

std::vector<DiscoveredDevice> Discoverer::listen_for(std::chrono::milliseconds duration) {
  Impl& d = *impl_;
  d.io.restart();
  d.done = false;
  asio::steady_timer timer(d.io, duration);
  timer.async_wait([&d](boost::system::error_code) {
    d.done = true;
    boost::system::error_code ec;
    d.socket.cancel(ec);
  });
  d.read();
  d.io.run();
  return d.list.devices();
}

std::vector<DiscoveredDevice> discover(const DiscoveryOptions& options,
                                       std::chrono::milliseconds timeout) {
  Discoverer discoverer(options);
  return discoverer.listen_for(timeout);
}

}  // namespace uavtrack::driver
