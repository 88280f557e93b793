#pragma once
// The systemd watchdog, fed only while the daemon is healthy. Each health
// check is a Heartbeat (beaten by the control loop, by the CAN receive path,
// from any thread) and the longest age it may reach. tick() sends WATCHDOG=1
// every period/2 while every check is fresh; as soon as one goes stale the
// pings stop (systemd then kills and restarts the service after WatchdogSec)
// and STATUS= says which check and how old it is. A check never beaten
// counts from the watchdog's construction, so a loop that never starts is
// caught as well.
//
// tick() uses the injected clock (tests drive it with a ManualClock); the
// daemon runs it from a thread of its own with start() so that a stalled
// control loop cannot also stall the watchdog logic.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/daemon/sd_notify.hpp"

namespace dvlc::onboard {

class Heartbeat {
 public:
  void beat(hal::Time now) { ns_.store(now.count(), std::memory_order_relaxed); }
  std::optional<hal::Time> last() const {
    const int64_t v = ns_.load(std::memory_order_relaxed);
    return v == kNever ? std::nullopt : std::optional<hal::Time>(hal::Time(v));
  }

 private:
  static constexpr int64_t kNever = INT64_MIN;
  std::atomic<int64_t> ns_{kNever};
};

struct WatchdogStats {
  uint64_t pings = 0;
  uint64_t withheld = 0;  // ticks at which a ping was due but a check was stale
  uint64_t stalls = 0;    // healthy -> stale transitions
};

struct WatchdogTick {
  bool pinged = false;
  bool healthy = true;
  std::string stale;  // "control_loop: last beat 1.20 s ago (limit 0.50 s)" when unhealthy
};

class Watchdog {
 public:
  // period: WATCHDOG_USEC (watchdog_period_from_environment()).
  Watchdog(SdNotifier& notifier, const hal::Clock& clock, hal::Duration period);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Register before start(); the heartbeat must outlive the watchdog.
  void add_check(std::string name, const Heartbeat& beat, hal::Duration max_age);

  WatchdogTick tick();
  // The first stale check, described; "" when all are fresh.
  std::string stale_check() const;

  // Ticks every period/8 on this thread until stop() (or destruction).
  void start();
  void stop();

  hal::Duration period() const { return period_; }
  // The clock checks are aged on: beat them with its now().
  const hal::Clock& clock() const { return clock_; }
  hal::Duration ping_interval() const { return period_ / 2; }
  WatchdogStats stats() const;

 private:
  struct Check {
    std::string name;
    const Heartbeat* beat;
    hal::Duration max_age;
  };

  SdNotifier& notifier_;
  const hal::Clock& clock_;
  hal::Duration period_;
  hal::Time created_;
  std::optional<hal::Time> last_ping_;
  bool healthy_ = true;
  std::vector<Check> checks_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
  WatchdogStats stats_;
};

}  // namespace dvlc::onboard
