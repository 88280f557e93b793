#include "drivers/can/udp_can_bus.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "drivers/can/can_bus_stats_text.hpp"
#include "drivers/can/cannelloni_codec.hpp"
#include "drivers/can/fd_wait.hpp"

namespace dvlc::drivers {

namespace {
constexpr int kReceiveBufferBytes = 4 * 1024 * 1024;

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
}  // namespace

std::unique_ptr<UdpCanBus> UdpCanBus::open(const std::string& group, uint16_t port, const hal::Clock& clock,
                                           SetupStatus& status) {
  std::unique_ptr<UdpCanBus> bus(new UdpCanBus(clock));
  bus->group_ = group;
  bus->port_ = port;
  in_addr g{};
  if (::inet_pton(AF_INET, group.c_str(), &g) != 1 || (ntohl(g.s_addr) >> 28) != 0xE) {
    status = SetupStatus::failure("udp CAN bus: '" + group + "' is not an IPv4 multicast address (use 239.x.y.z)");
    return nullptr;
  }
  bus->group_addr_ = g.s_addr;
  in_addr lo{};
  lo.s_addr = htonl(INADDR_LOOPBACK);
  const std::string where = "udp CAN bus " + group + ":" + std::to_string(port) + ": ";

  bus->rx_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  bus->tx_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (bus->rx_fd_ < 0 || bus->tx_fd_ < 0) {
    status = SetupStatus::failure(where + errno_text("socket"));
    return nullptr;
  }
  const int one = 1;
  ::setsockopt(bus->rx_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  ::setsockopt(bus->rx_fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  ::setsockopt(bus->rx_fd_, SOL_SOCKET, SO_RCVBUF, &kReceiveBufferBytes, sizeof kReceiveBufferBytes);
  sockaddr_in bind_addr{};
  bind_addr.sin_family = AF_INET;
  bind_addr.sin_port = htons(port);
  bind_addr.sin_addr = g;  // only datagrams for the group
  if (::bind(bus->rx_fd_, reinterpret_cast<sockaddr*>(&bind_addr), sizeof bind_addr) < 0) {
    status = SetupStatus::failure(where + errno_text("bind") + " (is the port used by a non-multicast socket?)");
    return nullptr;
  }
  ip_mreq mreq{};
  mreq.imr_multiaddr = g;
  mreq.imr_interface = lo;
  if (::setsockopt(bus->rx_fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) < 0) {
    status = SetupStatus::failure(where + errno_text("IP_ADD_MEMBERSHIP on 127.0.0.1") +
                                  " (the loopback interface must accept multicast)");
    return nullptr;
  }
  ::setsockopt(bus->rx_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &one, sizeof one);

  sockaddr_in tx_addr{};
  tx_addr.sin_family = AF_INET;
  tx_addr.sin_addr = lo;
  tx_addr.sin_port = 0;
  if (::bind(bus->tx_fd_, reinterpret_cast<sockaddr*>(&tx_addr), sizeof tx_addr) < 0) {
    status = SetupStatus::failure(where + errno_text("bind send socket to 127.0.0.1"));
    return nullptr;
  }
  socklen_t alen = sizeof tx_addr;
  ::getsockname(bus->tx_fd_, reinterpret_cast<sockaddr*>(&tx_addr), &alen);
  bus->own_port_ = ntohs(tx_addr.sin_port);
  const unsigned char ttl = 0;  // never leave the host
  ::setsockopt(bus->tx_fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  const unsigned char loop = 1;
  if (::setsockopt(bus->tx_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) < 0 ||
      ::setsockopt(bus->tx_fd_, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) < 0) {
    status = SetupStatus::failure(where + errno_text("IP_MULTICAST_LOOP/IP_MULTICAST_IF"));
    return nullptr;
  }
  status = SetupStatus::success();
  return bus;
}

UdpCanBus::~UdpCanBus() {
  if (rx_fd_ >= 0) ::close(rx_fd_);
  if (tx_fd_ >= 0) ::close(tx_fd_);
}

std::string UdpCanBus::uri() const { return "udp:" + group_ + ":" + std::to_string(port_); }

hal::IoResult UdpCanBus::send(const hal::CanFrame& frame, hal::Duration deadline) {
  if (!frame.valid()) {
    std::lock_guard lock(mu_);
    ++stats_.errors;
    last_error_ = "invalid frame " + hal::to_string(frame);
    return hal::IoResult::Error;
  }
  std::array<uint8_t, kCannelloniHeaderSize + 4 + 2 + hal::kCanFdMaxData> buf{};
  std::size_t n = 0;
  std::size_t bytes;
  {
    std::lock_guard lock(mu_);
    bytes = encode_cannelloni(std::span<const hal::CanFrame>(&frame, 1), seq_no_++, buf, n);
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port_);
  to.sin_addr.s_addr = group_addr_;
  for (;;) {
    const ssize_t r = ::sendto(tx_fd_, buf.data(), bytes, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&to), sizeof to);
    if (r == static_cast<ssize_t>(bytes)) {
      std::lock_guard lock(mu_);
      ++stats_.tx;
      return hal::IoResult::Ok;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == ENOBUFS)) {
      if (deadline > hal::Duration::zero() && wait_fd(tx_fd_, POLLOUT, deadline) == FdWait::Ready) {
        deadline = hal::Duration::zero();  // one retry after the wait
        continue;
      }
      std::lock_guard lock(mu_);
      ++stats_.would_block;
      return hal::IoResult::WouldBlock;
    }
    std::lock_guard lock(mu_);
    ++stats_.errors;
    last_error_ = errno_text("sendto");
    return hal::IoResult::Error;
  }
}

bool UdpCanBus::pop_pending(hal::CanFrame& frame) {
  std::lock_guard lock(mu_);
  if (pending_.empty()) return false;
  frame = pending_.front();
  pending_.pop_front();
  ++stats_.rx;
  return true;
}

void UdpCanBus::drain_socket() {
  std::array<uint8_t, 2048> buf;
  for (;;) {
    sockaddr_in from{};
    socklen_t flen = sizeof from;
    const ssize_t r = ::recvfrom(rx_fd_, buf.data(), buf.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &flen);
    if (r < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN) {
        std::lock_guard lock(mu_);
        ++stats_.errors;
        last_error_ = errno_text("recvfrom");
      }
      return;
    }
    if (from.sin_addr.s_addr == htonl(INADDR_LOOPBACK) && ntohs(from.sin_port) == own_port_) continue;  // our own
    auto packet = decode_cannelloni(std::span<const uint8_t>(buf.data(), static_cast<std::size_t>(r)));
    const auto now = clock_.now();
    std::lock_guard lock(mu_);
    if (!packet.ok) {
      ++stats_.dropped;
      last_error_ = "bad packet: " + packet.error;
    }
    for (auto& f : packet.frames) {
      if (!hal::passes(filters_, f)) continue;
      f.timestamp = now;
      pending_.push_back(f);
    }
  }
}

hal::IoResult UdpCanBus::receive(hal::CanFrame& frame, hal::Duration timeout) {
  if (pop_pending(frame)) return hal::IoResult::Ok;
  drain_socket();
  if (pop_pending(frame)) return hal::IoResult::Ok;
  if (timeout <= hal::Duration::zero()) return hal::IoResult::WouldBlock;
  // Wait until a datagram of another member arrives or the timeout passes.
  hal::Duration left = timeout;
  for (int spins = 0; spins < 1000; ++spins) {
    const auto t0 = std::chrono::steady_clock::now();
    const FdWait w = wait_fd(rx_fd_, POLLIN, left);
    if (w == FdWait::Error) return hal::IoResult::Error;
    if (w == FdWait::Timeout) return hal::IoResult::Timeout;
    drain_socket();
    if (pop_pending(frame)) return hal::IoResult::Ok;
    left -= std::chrono::duration_cast<hal::Duration>(std::chrono::steady_clock::now() - t0);
    if (left <= hal::Duration::zero()) return hal::IoResult::Timeout;
  }
  return hal::IoResult::Timeout;
}

bool UdpCanBus::set_filters(std::span<const hal::CanFilter> filters) {
  std::lock_guard lock(mu_);
  filters_.assign(filters.begin(), filters.end());
  return true;
}

hal::CanBusStats UdpCanBus::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

std::string UdpCanBus::status() const {
  std::lock_guard lock(mu_);
  std::string s = uri() + " (cannelloni v2, member 127.0.0.1:" + std::to_string(own_port_) + ") state=error-active " +
                  format_can_stats(stats_);
  if (!last_error_.empty()) s += " last_error=\"" + last_error_ + "\"";
  return s;
}

}  // namespace dvlc::drivers
