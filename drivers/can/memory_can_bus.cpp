#include "drivers/can/memory_can_bus.hpp"

#include <algorithm>
#include <map>

#include "drivers/can/can_bus_stats_text.hpp"

namespace dvlc::drivers {

namespace {
std::mutex g_registry_mu;
std::map<std::string, std::weak_ptr<MemoryCanHub>>& registry() {
  static std::map<std::string, std::weak_ptr<MemoryCanHub>> r;
  return r;
}
}  // namespace

std::shared_ptr<MemoryCanHub> MemoryCanHub::get(const std::string& name) {
  std::lock_guard lock(g_registry_mu);
  auto& slot = registry()[name];
  if (auto hub = slot.lock()) return hub;
  auto hub = std::make_shared<MemoryCanHub>(name);
  slot = hub;
  return hub;
}

void MemoryCanHub::set_state(hal::CanBusState s) {
  std::lock_guard lock(mu_);
  if (s == hal::CanBusState::BusOff && state_ != hal::CanBusState::BusOff) ++bus_off_count_;
  state_ = s;
}

hal::CanBusState MemoryCanHub::state() const {
  std::lock_guard lock(mu_);
  return state_;
}

uint64_t MemoryCanHub::bus_off_count() const {
  std::lock_guard lock(mu_);
  return bus_off_count_;
}

void MemoryCanHub::set_drop_rate(double p, uint32_t seed) {
  std::lock_guard lock(mu_);
  drop_rate_ = std::clamp(p, 0.0, 1.0);
  rng_.seed(seed);
}

std::size_t MemoryCanHub::members() const {
  std::lock_guard lock(mu_);
  return members_.size();
}

MemoryCanBus::MemoryCanBus(const std::string& name, const hal::Clock& clock, std::size_t queue_limit)
    : hub_(MemoryCanHub::get(name)), clock_(clock), queue_limit_(queue_limit) {
  std::lock_guard lock(hub_->mu_);
  hub_->members_.push_back(this);
}

MemoryCanBus::~MemoryCanBus() {
  std::lock_guard lock(hub_->mu_);
  std::erase(hub_->members_, this);
}

void MemoryCanBus::deliver_locked(const hal::CanFrame& frame) {
  if (!hal::passes(filters_, frame)) return;
  if (queue_.size() >= queue_limit_) {
    ++stats_.dropped;
    return;
  }
  hal::CanFrame f = frame;
  f.timestamp = clock_.now();
  queue_.push_back(f);
  cv_.notify_one();
}

hal::IoResult MemoryCanBus::send(const hal::CanFrame& frame, hal::Duration /*deadline*/) {
  std::lock_guard lock(hub_->mu_);
  if (!frame.valid()) {
    ++stats_.errors;
    return hal::IoResult::Error;
  }
  if (hub_->state_ == hal::CanBusState::BusOff) {
    ++stats_.errors;
    return hal::IoResult::Error;
  }
  ++stats_.tx;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (MemoryCanBus* m : hub_->members_) {
    if (m == this) continue;
    if (hub_->drop_rate_ > 0 && u(hub_->rng_) < hub_->drop_rate_) {
      ++m->stats_.dropped;
      continue;
    }
    m->deliver_locked(frame);
  }
  return hal::IoResult::Ok;
}

hal::IoResult MemoryCanBus::receive(hal::CanFrame& frame, hal::Duration timeout) {
  std::unique_lock lock(hub_->mu_);
  if (queue_.empty()) {
    if (timeout <= hal::Duration::zero()) return hal::IoResult::WouldBlock;
    // Real-time wait: only used by threaded callers; the single-threaded
    // runner always polls with a zero timeout.
    if (!cv_.wait_for(lock, timeout, [&] { return !queue_.empty(); })) return hal::IoResult::Timeout;
  }
  frame = queue_.front();
  queue_.pop_front();
  ++stats_.rx;
  return hal::IoResult::Ok;
}

bool MemoryCanBus::set_filters(std::span<const hal::CanFilter> filters) {
  std::lock_guard lock(hub_->mu_);
  filters_.assign(filters.begin(), filters.end());
  return true;
}

hal::CanBusState MemoryCanBus::state() const { return hub_->state(); }

hal::CanBusStats MemoryCanBus::stats() const {
  std::lock_guard lock(hub_->mu_);
  hal::CanBusStats s = stats_;
  s.bus_off_count = hub_->bus_off_count_;
  return s;
}

std::size_t MemoryCanBus::pending() const {
  std::lock_guard lock(hub_->mu_);
  return queue_.size();
}

std::string MemoryCanBus::status() const {
  const auto s = stats();
  std::size_t members = hub_->members();
  return "memory:" + hub_->name() + " state=" + hal::to_string(state()) + " members=" + std::to_string(members) +
         " pending=" + std::to_string(pending()) + " " + format_can_stats(s);
}

}  // namespace dvlc::drivers
