#include "drivers/lidar/vlp16_packet_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dvlc::drivers {

std::unique_ptr<Vlp16PacketSender> Vlp16PacketSender::open(const std::string& host, uint16_t port,
                                                           Vlp16EncoderConfig enc, SetupStatus& status) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1 || port == 0) {
    status = SetupStatus::failure("VLP-16 sender: '" + host + ":" + std::to_string(port) +
                                  "' is not an IPv4 address and port");
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    status = SetupStatus::failure(std::string("VLP-16 sender: ") + std::strerror(errno));
    if (fd >= 0) ::close(fd);
    return nullptr;
  }
  const int sndbuf = 1 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
  status = SetupStatus::success();
  return std::unique_ptr<Vlp16PacketSender>(new Vlp16PacketSender(fd, enc));
}

Vlp16PacketSender::~Vlp16PacketSender() {
  if (fd_ >= 0) ::close(fd_);
}

hal::IoResult Vlp16PacketSender::send_packet(const Vlp16PacketBytes& packet) {
  for (;;) {
    const ssize_t n = ::send(fd_, packet.data(), packet.size(), 0);
    if (n == static_cast<ssize_t>(packet.size())) {
      ++stats_.datagrams;
      return hal::IoResult::Ok;
    }
    if (n < 0 && errno == EINTR) continue;
    // ECONNREFUSED: nobody listens yet (the daemon not started); not fatal.
    ++stats_.send_errors;
    return hal::IoResult::Error;
  }
}

hal::IoResult Vlp16PacketSender::send_scan(const hal::LidarScan& scan) {
  encoder_.encode(scan, packets_);
  ++stats_.scans;
  hal::IoResult r = hal::IoResult::Ok;
  for (const auto& p : packets_)
    if (send_packet(p) != hal::IoResult::Ok) r = hal::IoResult::Error;
  return r;
}

}  // namespace dvlc::drivers
