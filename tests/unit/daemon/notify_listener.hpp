#pragma once
// A stand-in for systemd in tests: binds an AF_UNIX datagram socket (an
// abstract name or a path) and collects the notify messages sent to it.
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

namespace dvlc::test {

class NotifyListener {
 public:
  // "@name" (abstract) or an absolute path.
  explicit NotifyListener(std::string name) : name_(std::move(name)) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::memcpy(a.sun_path, name_.data(), name_.size());
    if (name_[0] == '@') a.sun_path[0] = '\0';
    else ::unlink(name_.c_str());
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a),
                 static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name_.size())) == 0;
  }
  ~NotifyListener() {
    ::close(fd_);
    if (name_[0] == '/') ::unlink(name_.c_str());
  }
  bool ok() const { return ok_; }
  const std::string& name() const { return name_; }

  // Every message that arrives within `wait`.
  std::vector<std::string> drain(std::chrono::milliseconds wait = std::chrono::milliseconds(0)) {
    std::vector<std::string> out;
    const auto end = std::chrono::steady_clock::now() + wait;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, std::max<int>(0, static_cast<int>(left.count()))) <= 0) break;
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n < 0) break;
      out.emplace_back(buf, static_cast<size_t>(n));
    }
    return out;
  }

 private:
  std::string name_;
  int fd_ = -1;
  bool ok_ = false;
};

}  // namespace dvlc::test
