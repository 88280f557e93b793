#pragma once
// The systemd notify protocol, implemented directly (no libsystemd): one
// AF_UNIX datagram per message to $NOTIFY_SOCKET, an absolute path or an
// abstract socket name written with a leading '@'. Messages are
// newline-separated assignments: READY=1, STATUS=..., WATCHDOG=1,
// STOPPING=1. Without $NOTIFY_SOCKET (not started by systemd, or not
// Type=notify) every call is a no-op that reports Disabled.
//
// The watchdog period comes from $WATCHDOG_USEC (set by WatchdogSec=); when
// $WATCHDOG_PID is set it must be this process, otherwise the watchdog is
// meant for another one.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "hal/clock.hpp"

namespace dvlc::onboard {

enum class NotifyResult { Sent, Disabled, Error };
const char* notify_result_name(NotifyResult r);

struct NotifyStats {
  uint64_t sent = 0;
  uint64_t errors = 0;
  std::string last_error;
};

class SdNotifier {
 public:
  // Reads $NOTIFY_SOCKET (and, with unset_environment, removes it so that
  // children do not inherit it, as sd_notify(1, ...) does).
  static SdNotifier from_environment(bool unset_environment = false);
  explicit SdNotifier(std::string socket_path = "");  // "" = disabled

  bool enabled() const { return !path_.empty(); }
  const std::string& socket_path() const { return path_; }

  // Any state string ("READY=1\nSTATUS=up"). Thread-safe (one sendto).
  NotifyResult notify(std::string_view state);
  NotifyResult ready(std::string_view status = {});
  NotifyResult status(std::string_view text);
  NotifyResult watchdog();
  NotifyResult stopping(std::string_view status = {});

  NotifyStats stats() const;

 private:
  struct Fd {
    int fd = -1;
    Fd() = default;
    explicit Fd(int f) : fd(f) {}
    Fd(Fd&& o) noexcept : fd(std::exchange(o.fd, -1)) {}
    Fd& operator=(Fd&& o) noexcept;
    ~Fd();
  };
  std::string path_;
  Fd fd_;
  std::unique_ptr<std::mutex> mu_ = std::make_unique<std::mutex>();
  NotifyStats stats_;
};

// $WATCHDOG_USEC as a duration; nothing when unset, invalid, zero, or when
// $WATCHDOG_PID names another process.
std::optional<hal::Duration> watchdog_period_from_environment();

}  // namespace dvlc::onboard
