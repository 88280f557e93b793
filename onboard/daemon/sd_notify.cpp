#include "onboard/daemon/sd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

namespace dvlc::onboard {

const char* notify_result_name(NotifyResult r) {
  switch (r) {
    case NotifyResult::Sent: return "sent";
    case NotifyResult::Disabled: return "disabled";
    case NotifyResult::Error: return "error";
  }
  return "?";
}

SdNotifier SdNotifier::from_environment(bool unset_environment) {
  const char* p = std::getenv("NOTIFY_SOCKET");
  SdNotifier n(p ? p : "");
  if (unset_environment) ::unsetenv("NOTIFY_SOCKET");
  return n;
}

SdNotifier::SdNotifier(std::string socket_path) : path_(std::move(socket_path)) {
  if (path_.empty()) return;
  if (path_[0] != '/' && path_[0] != '@') {
    stats_.last_error = "NOTIFY_SOCKET '" + path_ + "' is neither an absolute path nor an @abstract name";
    path_.clear();
    return;
  }
  fd_ = Fd(::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (fd_.fd < 0) stats_.last_error = std::string("socket(AF_UNIX): ") + std::strerror(errno);
}

SdNotifier::Fd& SdNotifier::Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd >= 0) ::close(fd);
    fd = std::exchange(o.fd, -1);
  }
  return *this;
}

SdNotifier::Fd::~Fd() {
  if (fd >= 0) ::close(fd);
}

NotifyStats SdNotifier::stats() const {
  std::lock_guard lock(*mu_);
  return stats_;
}

NotifyResult SdNotifier::notify(std::string_view state) {
  if (path_.empty()) return NotifyResult::Disabled;
  std::lock_guard lock(*mu_);
  if (fd_.fd < 0) {
    ++stats_.errors;
    return NotifyResult::Error;
  }
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path_.size() >= sizeof(addr.sun_path)) {
    ++stats_.errors;
    stats_.last_error = "NOTIFY_SOCKET path too long";
    return NotifyResult::Error;
  }
  std::memcpy(addr.sun_path, path_.data(), path_.size());
  if (path_[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path_.size());
  for (;;) {
    const ssize_t n = ::sendto(fd_.fd, state.data(), state.size(), MSG_NOSIGNAL, reinterpret_cast<sockaddr*>(&addr), len);
    if (n == static_cast<ssize_t>(state.size())) {
      ++stats_.sent;
      return NotifyResult::Sent;
    }
    if (n < 0 && errno == EINTR) continue;
    ++stats_.errors;
    stats_.last_error = std::string("sendto ") + path_ + ": " + std::strerror(errno);
    return NotifyResult::Error;
  }
}

NotifyResult SdNotifier::ready(std::string_view status) {
  if (status.empty()) return notify("READY=1");
  return notify("READY=1\nSTATUS=" + std::string(status));
}

NotifyResult SdNotifier::status(std::string_view text) { return notify("STATUS=" + std::string(text)); }

NotifyResult SdNotifier::watchdog() { return notify("WATCHDOG=1"); }

NotifyResult SdNotifier::stopping(std::string_view status) {
  if (status.empty()) return notify("STOPPING=1");
  return notify("STOPPING=1\nSTATUS=" + std::string(status));
}

std::optional<hal::Duration> watchdog_period_from_environment() {
  const char* usec = std::getenv("WATCHDOG_USEC");
  if (!usec) return std::nullopt;
  if (const char* pid = std::getenv("WATCHDOG_PID")) {
    long p = 0;
    const std::string_view s(pid);
    if (std::from_chars(s.data(), s.data() + s.size(), p).ec != std::errc{} || p != ::getpid()) return std::nullopt;
  }
  uint64_t us = 0;
  const std::string_view s(usec);
  if (std::from_chars(s.data(), s.data() + s.size(), us).ec != std::errc{} || us == 0) return std::nullopt;
  return std::chrono::microseconds(us);
}

}  // namespace dvlc::onboard
