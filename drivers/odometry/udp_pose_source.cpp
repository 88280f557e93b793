#include "drivers/odometry/udp_pose_source.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace dvlc::drivers {

std::unique_ptr<UdpPoseSource> UdpPoseSource::open(const UdpPoseSourceConfig& cfg, const hal::Clock& clock,
                                                   SetupStatus& status) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(cfg.port);
  if (::inet_pton(AF_INET, cfg.bind_address.c_str(), &addr.sin_addr) != 1) {
    status = SetupStatus::failure("odometry: bind address '" + cfg.bind_address + "' is not an IPv4 address");
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    status = SetupStatus::failure(std::string("odometry: socket(): ") + std::strerror(errno));
    return nullptr;
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd);
    status = SetupStatus::failure("odometry: cannot bind UDP " + cfg.bind_address + ":" + std::to_string(cfg.port) +
                                  ": " + std::strerror(e));
    return nullptr;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  status = SetupStatus::success();
  return std::unique_ptr<UdpPoseSource>(new UdpPoseSource(cfg, clock, fd, ntohs(addr.sin_port)));
}

UdpPoseSource::UdpPoseSource(const UdpPoseSourceConfig& cfg, const hal::Clock& clock, int fd, uint16_t port)
    : cfg_(cfg), clock_(clock), fd_(fd), port_(port) {}

UdpPoseSource::~UdpPoseSource() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpPoseSource::drain() {
  std::array<uint8_t, 256> buf;
  for (;;) {
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    ++stats_.datagrams;
    odometry::Datagram d;
    const auto r = odometry::decode(std::span<const uint8_t>(buf.data(), static_cast<size_t>(n)), d);
    if (r != odometry::DecodeResult::Ok) {
      ++stats_.malformed;
      stats_.last_error = r;
      continue;
    }
    if (last_ && !odometry::seq_newer(d.seq, last_seq_) && last_seq_ - d.seq < kRestartGap) {
      ++stats_.out_of_order;
      continue;
    }
    ++stats_.accepted;
    last_seq_ = d.seq;
    last_ = hal::PoseStamped{clock_.now(), d.pose};
  }
}

std::optional<hal::PoseStamped> UdpPoseSource::latest() {
  drain();
  if (!last_) return std::nullopt;
  if (clock_.now() - last_->stamp > cfg_.staleness) {
    ++stats_.stale_reads;
    return std::nullopt;
  }
  return last_;
}

std::optional<hal::Duration> UdpPoseSource::age() const {
  if (!last_) return std::nullopt;
  return clock_.now() - last_->stamp;
}

bool UdpPoseSource::wait_readable(hal::Duration timeout) const {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count());
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

std::string UdpPoseSource::status() const {
  std::string s = "odometry udp:" + cfg_.bind_address + ":" + std::to_string(port_) +
                  " accepted=" + std::to_string(stats_.accepted) + " malformed=" + std::to_string(stats_.malformed) +
                  " out_of_order=" + std::to_string(stats_.out_of_order);
  const auto a = age();
  if (!a) return s + " (no pose yet: is the odometry process sending to this port?)";
  s += " age=" + std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(*a).count()) + "ms";
  if (*a > cfg_.staleness) s += " STALE (limit " +
                                std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(cfg_.staleness).count()) +
                                "ms)";
  if (stats_.malformed) s += std::string(" last error: ") + odometry::decode_result_name(stats_.last_error);
  return s;
}

}  // namespace dvlc::drivers
