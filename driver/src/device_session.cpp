#include "uavtrack/driver/device_session.hpp"

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "uavtrack/driver/detail/asio_udp.hpp"
#include "uavtrack/driver/detail/datagram_batch.hpp"
#include "uavtrack/driver/detail/datagram_reader.hpp"

namespace uavtrack::driver {

namespace asio = boost::asio;
using udp = asio::ip::udp;

struct DeviceSession::Impl {
  Impl(DeviceSessionConfig cfg, DeviceSessionCallbacks cbs, std::span<core::Point> buffer)
      : config(std::move(cfg)),
        callbacks(std::move(cbs)),
        broadcast_socket(io),
        cmd_socket(io),
        data_socket(io),
        timer(io),
        cmd_sink(cmd_socket),
        points(buffer.size() >= kMaxPointsPerPacket ? buffer : std::span<core::Point>(own_points)),
        logic(config.session) {
    const auto bcast_addr = detail::parse_address(config.broadcast_bind, "broadcast bind");
    host_addr = detail::parse_address(config.host_bind, "host bind");
    detail::open_and_bind(broadcast_socket, bcast_addr, config.broadcast_port, true);
    detail::open_and_bind(cmd_socket, host_addr, config.cmd_port, false);
    detail::open_and_bind(data_socket, host_addr, config.data_port, false);
    boost::system::error_code ec;
    data_socket.set_option(asio::socket_base::receive_buffer_size(config.receive_buffer_bytes), ec);
    bound_broadcast_port = broadcast_socket.local_endpoint().port();
    bound_cmd_port = cmd_socket.local_endpoint().port();
    bound_data_port = data_socket.local_endpoint().port();
    logic.set_host_ports(bound_data_port, bound_cmd_port, bound_data_port);
    // The data socket leaves the reactor for a thread of its own (a datagram every 0.4 ms).
    data_reader = std::make_unique<detail::DatagramReader>(
        data_socket.release(),
        [this](std::span<const std::uint8_t> datagram, const Endpoint& from,
               std::int64_t received_ns) { on_data(datagram, from, received_ns); },
        callbacks.quiet_for);
  }

  // The host address towards a device: the bound address, or the one the routing table picks
  // (a probe socket, opened only when a handshake begins).
  std::optional<Ipv4> local_ip_towards(const Endpoint& device) {
    if (!host_addr.is_unspecified()) return host_addr.to_bytes();
    boost::system::error_code ec;
    udp::socket probe(io);
    probe.open(udp::v4(), ec);
    if (ec) return std::nullopt;
    probe.connect(udp::endpoint(asio::ip::address_v4(device.ip), device.port), ec);
    if (ec) return std::nullopt;
    const auto local = probe.local_endpoint(ec);
    if (ec || !local.address().is_v4()) return std::nullopt;
    return local.address().to_v4().to_bytes();
  }

  void flush_events() {
    std::vector<SessionEvent> events;
    {
      const std::lock_guard lock(mutex);
      events = logic.take_events();
    }
    if (callbacks.on_event) {
      for (const auto& e : events) callbacks.on_event(e);
    }
  }

  // Broadcasts as the data: every datagram waiting read in batches. Anyone may send to this
  // port; a stranger's datagram costs one decode, nothing more.
  void read_broadcast() {
    broadcast_socket.async_wait(udp::socket::wait_read, [this](boost::system::error_code ec) {
      if (ec == asio::error::operation_aborted || !broadcast_socket.is_open()) return;
      if (!ec) {
        bool have_events = false;
        broadcast_batch.drain(broadcast_socket.native_handle(),
                              [this, &have_events](std::span<const std::uint8_t> datagram,
                                                   const Endpoint& from, std::int64_t) {
                                const std::lock_guard lock(mutex);
                                logic.on_broadcast_datagram(SteadyClock::now(), from, datagram,
                                                            local_ip_of, cmd_sink);
                                have_events = have_events || logic.has_events();
                              });
        if (have_events) flush_events();
      }
      read_broadcast();
    });
  }

  void read_command() {
    cmd_socket.async_receive_from(
        asio::buffer(cmd_buf), cmd_from, [this](boost::system::error_code ec, std::size_t n) {
          if (ec == asio::error::operation_aborted || !cmd_socket.is_open()) return;
          if (!ec) {
            {
              const std::lock_guard lock(mutex);
              logic.on_command_datagram(SteadyClock::now(), detail::from_asio(cmd_from),
                                        std::span<const std::uint8_t>(cmd_buf.data(), n), cmd_sink);
            }
            flush_events();
          }
          read_command();
        });
  }

  void on_data(std::span<const std::uint8_t> datagram, const Endpoint& from,
               std::int64_t received_ns) {
    DataResult r;
    bool have_events = false;
    {
      const std::lock_guard lock(mutex);
      r = logic.on_data_datagram(SteadyClock::now(), from, datagram, points);
      have_events = logic.has_events();
    }
    // Malformed datagrams from the device go on too: the recorder keeps what came, and the
    // pipeline's decoder counts them as replay does.
    if (r.verdict != DataVerdict::foreign && callbacks.on_datagram)
      callbacks.on_datagram(datagram, from, received_ns);
    if (r.verdict == DataVerdict::points && callbacks.on_points) {
      callbacks.on_points(r.points, points.first(r.points.point_count));
    } else if (r.verdict == DataVerdict::imu && callbacks.on_imu) {
      callbacks.on_imu(r.imu);
    }
    if (have_events) asio::post(io, [this] { flush_events(); });  // events: the session's thread
  }

  void arm_timer() {
    timer.expires_after(config.tick);
    timer.async_wait([this](boost::system::error_code ec) {
      if (ec == asio::error::operation_aborted) return;
      {
        const std::lock_guard lock(mutex);
        logic.poll(SteadyClock::now(), cmd_sink);
      }
      flush_events();
      arm_timer();
    });
  }

  DeviceSessionConfig config;
  DeviceSessionCallbacks callbacks;
  asio::io_context io;
  udp::socket broadcast_socket;
  udp::socket cmd_socket;
  udp::socket data_socket;  // opened and bound here, then read by data_reader
  asio::steady_timer timer;
  detail::SocketSink cmd_sink;
  asio::ip::address_v4 host_addr;
  const SessionLogic::LocalAddressOf local_ip_of = [this](const Endpoint& device) {
    return local_ip_towards(device);
  };
  std::array<core::Point, kMaxPointsPerPacket> own_points{};
  std::span<core::Point> points;
  std::array<std::uint8_t, 2048> cmd_buf{};
  detail::DatagramBatch broadcast_batch;
  udp::endpoint cmd_from;
  mutable std::mutex mutex;
  SessionLogic logic;
  std::uint16_t bound_broadcast_port = 0;
  std::uint16_t bound_cmd_port = 0;
  std::uint16_t bound_data_port = 0;
  std::thread thread;
  bool started = false;
  bool stopped = false;
  std::unique_ptr<detail::DatagramReader> data_reader;  // last: stopped before the rest goes
};

DeviceSession::DeviceSession(DeviceSessionConfig config, DeviceSessionCallbacks callbacks,
                             std::span<core::Point> point_buffer)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(callbacks), point_buffer)) {}

DeviceSession::~DeviceSession() { stop(); }

void DeviceSession::start() {
  Impl& d = *impl_;
  if (d.started || d.stopped) return;
  d.started = true;
  d.read_broadcast();
  d.read_command();
  d.arm_timer();
  d.thread = std::thread([&d] { d.io.run(); });
  d.data_reader->start();
}

void DeviceSession::stop() {
  Impl& d = *impl_;
  if (d.stopped) return;
  d.stopped = true;
  d.data_reader->stop();
  auto leave = [&d] {
    {
      const std::lock_guard lock(d.mutex);
      d.logic.shutdown(d.cmd_sink);
    }
    boost::system::error_code ec;
    d.timer.cancel();
    d.broadcast_socket.close(ec);
    d.cmd_socket.close(ec);
    d.io.stop();  // a handler already due would otherwise re-arm the timer
  };
  if (d.started) {
    asio::post(d.io, leave);
    d.thread.join();
  } else {
    leave();
  }
}

SessionSnapshot DeviceSession::snapshot() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->logic.snapshot();
}

SessionState DeviceSession::state() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->logic.state();
}

std::uint16_t DeviceSession::broadcast_port() const { return impl_->bound_broadcast_port; }
std::uint16_t DeviceSession::cmd_port() const { return impl_->bound_cmd_port; }
std::uint16_t DeviceSession::data_port() const { return impl_->bound_data_port; }

}  // namespace uavtrack::driver
