#include "drivers/lidar/vlp16_lidar.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace dvlc::drivers {

std::unique_ptr<Vlp16Lidar> Vlp16Lidar::open(const Vlp16LidarConfig& cfg, const hal::Clock& clock,
                                             SetupStatus& status) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(cfg.port);
  if (::inet_pton(AF_INET, cfg.bind_address.c_str(), &addr.sin_addr) != 1) {
    status = SetupStatus::failure("VLP-16: bind address '" + cfg.bind_address +
                                  "' is not an IPv4 address (0.0.0.0 for every interface)");
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    status = SetupStatus::failure(std::string("VLP-16: socket(): ") + std::strerror(errno));
    return nullptr;
  }
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &cfg.receive_buffer_bytes, sizeof cfg.receive_buffer_bytes);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd);
    status = SetupStatus::failure("VLP-16: cannot bind UDP " + cfg.bind_address + ":" + std::to_string(cfg.port) +
                                  ": " + std::strerror(e) +
                                  (e == EADDRINUSE ? " (another process, e.g. a second dvlcd or a ROS velodyne "
                                                     "driver, is using the port)"
                                                   : ""));
    return nullptr;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  status = SetupStatus::success();
  return std::unique_ptr<Vlp16Lidar>(new Vlp16Lidar(cfg, clock, fd, ntohs(addr.sin_port)));
}

Vlp16Lidar::Vlp16Lidar(const Vlp16LidarConfig& cfg, const hal::Clock& clock, int fd, uint16_t port)
    : cfg_(cfg), clock_(clock), fd_(fd), port_(port), assembler_({cfg.min_range, cfg.max_range}) {}

Vlp16Lidar::~Vlp16Lidar() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<hal::LidarScan> Vlp16Lidar::poll() {
  std::array<uint8_t, 2048> buf;
  for (;;) {
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) ++stats_.receive_errors;
      break;
    }
    ++stats_.datagrams;
    stats_.last_packet = clock_.now();
    if (static_cast<size_t>(n) != vlp16::kPacketSize) {
      ++stats_.wrong_size;
      continue;
    }
    assembler_.add_packet(std::span<const uint8_t>(buf.data(), static_cast<size_t>(n)), stats_.last_packet);
  }
  return assembler_.take();
}

bool Vlp16Lidar::wait_readable(hal::Duration timeout) const {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count());
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

std::string Vlp16Lidar::status() const {
  const auto& a = assembler_.stats();
  std::string s = "vlp16 udp:" + cfg_.bind_address + ":" + std::to_string(port_) + " datagrams=" +
                  std::to_string(stats_.datagrams) + " scans=" + std::to_string(a.scans) +
                  " bad=" + std::to_string(a.bad_packets + stats_.wrong_size) +
                  " overwritten=" + std::to_string(a.scans_overwritten);
  if (stats_.datagrams == 0) s += " (no packet yet: check the sensor's destination IP/port and the cable)";
  else if (a.bad_packets) s += std::string(" last error: ") + vlp16::decode_result_name(a.last_error);
  return s;
}

}  // namespace dvlc::drivers
