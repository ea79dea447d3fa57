#include "uavtrack/driver/emulator/emulator.hpp"

#include <array>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <mutex>
#include <thread>

#include "uavtrack/driver/detail/asio_udp.hpp"

namespace uavtrack::driver::emulator {

namespace asio = boost::asio;
using udp = asio::ip::udp;

namespace {

// Drops datagrams to non-loopback addresses unless they are allowed.
class GuardedSink final : public DatagramSink {
 public:
  GuardedSink(udp::socket& socket, bool allow_non_loopback, std::atomic<std::uint64_t>& blocked)
      : inner_(socket), allow_(allow_non_loopback), blocked_(blocked) {}
  void send(const Endpoint& to, std::span<const std::uint8_t> datagram) override {
    if (!allow_ && !is_loopback(to.ip)) {
      blocked_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    inner_.send(to, datagram);
  }

 private:
  detail::SocketSink inner_;
  bool allow_;
  std::atomic<std::uint64_t>& blocked_;
};

}  // namespace

struct Emulator::Impl {
  Impl(EmulatorConfig config, std::shared_ptr<PacketFeed> feed, EmulatorNetConfig n)
      : net(std::move(n)),
        cmd_socket(io),
        data_socket(io),
        timer(io),
        control_sink(cmd_socket, net.allow_non_loopback, blocked),
        data_sink(data_socket, net.allow_non_loopback, blocked),
        logic(std::move(config), std::move(feed), SteadyClock::now()) {
    const auto address = detail::parse_address(net.device_ip, "device ip");
    detail::open_and_bind(cmd_socket, address, net.cmd_port, false);
    detail::open_and_bind(data_socket, address, 0, false);
    boost::system::error_code ec;
    cmd_socket.set_option(asio::socket_base::broadcast(true), ec);
    data_socket.set_option(asio::socket_base::send_buffer_size(4 * 1024 * 1024), ec);
    command_endpoint = detail::from_asio(cmd_socket.local_endpoint());
  }

  void read_command() {
    cmd_socket.async_receive_from(
        asio::buffer(buffer), from, [this](boost::system::error_code ec, std::size_t n) {
          if (ec == asio::error::operation_aborted || !cmd_socket.is_open()) return;
          if (!ec) {
            const std::lock_guard lock(mutex);
            logic.on_command_datagram(SteadyClock::now(), detail::from_asio(from),
                                      std::span<const std::uint8_t>(buffer.data(), n),
                                      control_sink);
          }
          read_command();
        });
  }

  void arm_timer() {
    timer.expires_after(net.tick);
    timer.async_wait([this](boost::system::error_code ec) {
      if (ec == asio::error::operation_aborted) return;
      {
        const std::lock_guard lock(mutex);
        logic.poll(SteadyClock::now(), control_sink, data_sink);
      }
      arm_timer();
    });
  }

  EmulatorNetConfig net;
  asio::io_context io;
  udp::socket cmd_socket;
  udp::socket data_socket;
  asio::steady_timer timer;
  std::atomic<std::uint64_t> blocked{0};
  GuardedSink control_sink;
  GuardedSink data_sink;
  mutable std::mutex mutex;
  EmulatorLogic logic;
  Endpoint command_endpoint;
  std::array<std::uint8_t, 2048> buffer{};
  udp::endpoint from;
  std::thread thread;
  bool started = false;
  bool stopped = false;
};

Emulator::Emulator(EmulatorConfig config, std::shared_ptr<PacketFeed> feed, EmulatorNetConfig net)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(feed), std::move(net))) {}

Emulator::~Emulator() { stop(); }

void Emulator::start() {
  Impl& d = *impl_;
  if (d.started || d.stopped) return;
  d.started = true;
  d.read_command();
  d.arm_timer();
  d.thread = std::thread([&d] { d.io.run(); });
}

void Emulator::stop() {
  Impl& d = *impl_;
  if (d.stopped) return;
  d.stopped = true;
  auto close = [&d] {
    boost::system::error_code ec;
    d.timer.cancel();
    d.cmd_socket.close(ec);
    d.data_socket.close(ec);
    d.io.stop();  // a handler already due would otherwise re-arm the timer
  };
  if (d.started) {
    asio::post(d.io, close);
    d.thread.join();
  } else {
    close();
  }
}

void Emulator::silence(Millis duration) {
  const std::lock_guard lock(impl_->mutex);
  impl_->logic.silence(SteadyClock::now(), duration);
}

void Emulator::reboot() {
  const std::lock_guard lock(impl_->mutex);
  impl_->logic.reboot(SteadyClock::now());
}

void Emulator::set_faults(const FaultConfig& faults) {
  const std::lock_guard lock(impl_->mutex);
  impl_->logic.set_faults(faults);
}

void Emulator::set_status_word(std::uint32_t word) {
  const std::lock_guard lock(impl_->mutex);
  impl_->logic.set_status_word(word);
}

EmulatorSnapshot Emulator::snapshot() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->logic.snapshot(SteadyClock::now());
}

Endpoint Emulator::command_endpoint() const { return impl_->command_endpoint; }

std::uint64_t Emulator::blocked_sends() const {
  return impl_->blocked.load(std::memory_order_relaxed);
}

}  // namespace uavtrack::driver::emulator
