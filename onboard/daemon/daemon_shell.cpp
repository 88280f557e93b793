#include "onboard/daemon/daemon_shell.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <memory>
#include <spdlog/spdlog.h>

namespace dvlc::onboard {

namespace {

// SIGTERM and SIGINT blocked in every thread and read from a signalfd by the loop.
class SignalFd {
 public:
  SignalFd() {
    sigemptyset(&mask_);
    sigaddset(&mask_, SIGTERM);
    sigaddset(&mask_, SIGINT);
    ::pthread_sigmask(SIG_BLOCK, &mask_, &old_);
    fd_ = ::signalfd(-1, &mask_, SFD_CLOEXEC | SFD_NONBLOCK);
  }
  ~SignalFd() {
    if (fd_ >= 0) ::close(fd_);
    ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  // The signal's name when one arrived within `timeout`, else "".
  std::string wait(hal::Duration timeout) {
    pollfd p{fd_, POLLIN, 0};
    const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count());
    if (::poll(&p, 1, std::max(0, ms)) <= 0) return "";
    signalfd_siginfo si{};
    if (::read(fd_, &si, sizeof si) != sizeof si) return "";
    return si.ssi_signo == SIGTERM ? "SIGTERM" : si.ssi_signo == SIGINT ? "SIGINT" : "signal";
  }

 private:
  sigset_t mask_{}, old_{};
  int fd_ = -1;
};

}  // namespace

DaemonShell::DaemonShell(DaemonShellOptions options, DaemonHooks hooks, const hal::Clock& clock)
    : opt_(std::move(options)),
      hooks_(std::move(hooks)),
      clock_(clock),
      lifecycle_(
          LifecycleHooks{
              hooks_.configure,
              hooks_.activate,
              hooks_.deactivate,
              hooks_.cleanup,
              hooks_.quick_stop,
              [this](const std::string& reason) {
                if (hooks_.tell_team) hooks_.tell_team(reason);
                if (hooks_.save_state) hooks_.save_state(store_);
                spdlog::info("{}: state saved under {} ({} files written)", opt_.name, store_.dir(),
                             store_.stats().writes);
              }},
          opt_.name),
      notifier_(SdNotifier::from_environment(/*unset_environment=*/true)),
      store_(opt_.state_dir) {}

void DaemonShell::request_stop(const std::string& reason) {
  stop_reason_ = reason;
  stop_ = true;
}

int DaemonShell::run() {
  SignalFd signals;  // before any thread starts, so that every thread inherits the mask
  if (auto st = store_.open(); !st) {
    spdlog::error("{}: {}", opt_.name, st.message);
    return 1;
  }
  std::string err;
  auto history = store_.load_history(&err);
  if (!err.empty()) spdlog::warn("{}: {}", opt_.name, err);
  auto map = store_.load_map(&err);
  spdlog::info("{}: state dir {}: {} history, {} map", opt_.name, store_.dir(), history ? "restored" : "no saved",
               map ? std::to_string(map->size()) + "-byte" : std::string("no"));
  if (hooks_.restore_state) hooks_.restore_state(history, map);

  notifier_.status("configuring");
  if (!lifecycle_.configure()) {
    lifecycle_.shutdown("configure failed");
    return 1;
  }
  if (!lifecycle_.activate()) {
    lifecycle_.shutdown("activate failed");
    return 1;
  }

  std::unique_ptr<Watchdog> watchdog;
  if (const auto period = watchdog_period_from_environment()) {
    watchdog = std::make_unique<Watchdog>(notifier_, clock_, *period);
    watchdog->add_check("control_loop", control_beat_, opt_.loop_stall_limit);
    if (hooks_.register_health) hooks_.register_health(*watchdog);
    spdlog::info("{}: watchdog every {} ms (WatchdogSec {} ms)", opt_.name,
                 std::chrono::duration_cast<std::chrono::milliseconds>(watchdog->ping_interval()).count(),
                 std::chrono::duration_cast<std::chrono::milliseconds>(*period).count());
  }
  control_beat_.beat(clock_.now());
  if (watchdog) watchdog->start();
  notifier_.ready(std::string("active: ") + opt_.name);
  if (!notifier_.enabled()) spdlog::info("{}: not started by systemd (no NOTIFY_SOCKET): notify disabled", opt_.name);

  const hal::Time start = clock_.now();
  hal::Time next_status = start + opt_.status_period;
  std::string reason;
  while (!stop_) {
    const hal::Time now = clock_.now();
    control_beat_.beat(now);
    if (hooks_.step) hooks_.step(now);
    if (hooks_.status && now >= next_status) {
      notifier_.status(hooks_.status());
      next_status = now + opt_.status_period;
    }
    if (opt_.run_for > hal::Duration::zero() && now - start >= opt_.run_for) {
      reason = "run-for elapsed";
      break;
    }
    if (auto sig = signals.wait(opt_.control_period); !sig.empty()) {
      reason = sig;
      break;
    }
  }
  if (stop_) reason = stop_reason_;
  spdlog::info("{}: stopping ({})", opt_.name, reason);
  notifier_.stopping("stopping: " + reason);
  if (watchdog) watchdog->stop();
  lifecycle_.shutdown(reason);
  return 0;
}

}  // namespace dvlc::onboard
