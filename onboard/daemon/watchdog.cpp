#include "onboard/daemon/watchdog.hpp"

#include <cstdio>

namespace dvlc::onboard {

Watchdog::Watchdog(SdNotifier& notifier, const hal::Clock& clock, hal::Duration period)
    : notifier_(notifier), clock_(clock), period_(period), created_(clock.now()) {}

Watchdog::~Watchdog() { stop(); }

void Watchdog::add_check(std::string name, const Heartbeat& beat, hal::Duration max_age) {
  std::lock_guard lock(mu_);
  checks_.push_back({std::move(name), &beat, max_age});
}

std::string Watchdog::stale_check() const {
  const hal::Time now = clock_.now();
  for (const auto& c : checks_) {
    const auto last = c.beat->last();
    const hal::Duration age = now - (last ? *last : created_);
    if (age > c.max_age) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: %s %.2f s ago (limit %.2f s)", c.name.c_str(),
                    last ? "last beat" : "no beat since start", hal::to_seconds(age), hal::to_seconds(c.max_age));
      return buf;
    }
  }
  return "";
}

WatchdogTick Watchdog::tick() {
  std::lock_guard lock(mu_);
  WatchdogTick t;
  t.stale = stale_check();
  t.healthy = t.stale.empty();
  if (!t.healthy && healthy_) {
    ++stats_.stalls;
    notifier_.status("unhealthy, watchdog withheld: " + t.stale);
  } else if (t.healthy && !healthy_) {
    notifier_.status("healthy again");
  }
  healthy_ = t.healthy;
  const hal::Time now = clock_.now();
  const bool due = !last_ping_ || now - *last_ping_ >= ping_interval();
  if (!due) return t;
  if (!t.healthy) {
    ++stats_.withheld;
    return t;
  }
  notifier_.watchdog();
  last_ping_ = now;
  ++stats_.pings;
  t.pinged = true;
  return t;
}

void Watchdog::start() {
  if (thread_.joinable() || period_ <= hal::Duration::zero()) return;
  {
    std::lock_guard lock(mu_);
    stop_ = false;
  }
  thread_ = std::thread([this] {
    std::unique_lock lock(mu_);
    while (!stop_) {
      lock.unlock();
      tick();
      lock.lock();
      cv_.wait_for(lock, period_ / 8, [this] { return stop_; });
    }
  });
}

void Watchdog::stop() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

WatchdogStats Watchdog::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

}  // namespace dvlc::onboard
