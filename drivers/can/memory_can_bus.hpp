#pragma once
// memory:NAME — an in-process CAN bus. Every MemoryCanBus opened with the same
// name joins one MemoryCanHub; a frame sent by one member is queued for every
// other member whose filters accept it. The hub lets tests inject a bus state
// (bus-off refuses every send and delivers nothing) and frame loss.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"

namespace dvlc::drivers {

class MemoryCanBus;

class MemoryCanHub {
 public:
  // The hub of that name, created on first use; it lives while a member or a
  // caller holds it.
  static std::shared_ptr<MemoryCanHub> get(const std::string& name);

  const std::string& name() const { return name_; }
  void set_state(hal::CanBusState s);
  hal::CanBusState state() const;
  uint64_t bus_off_count() const;
  // Each delivery is lost with probability p (deterministic from seed).
  void set_drop_rate(double p, uint32_t seed = 1);
  std::size_t members() const;

  explicit MemoryCanHub(std::string name) : name_(std::move(name)) {}

 private:
  friend class MemoryCanBus;
  std::string name_;
  mutable std::mutex mu_;
  std::vector<MemoryCanBus*> members_;
  hal::CanBusState state_ = hal::CanBusState::ErrorActive;
  uint64_t bus_off_count_ = 0;
  double drop_rate_ = 0.0;
  std::mt19937 rng_{1};
};

class MemoryCanBus final : public hal::CanBus {
 public:
  static constexpr std::size_t kDefaultQueueLimit = 4096;

  MemoryCanBus(const std::string& name, const hal::Clock& clock, std::size_t queue_limit = kDefaultQueueLimit);
  ~MemoryCanBus() override;
  MemoryCanBus(const MemoryCanBus&) = delete;
  MemoryCanBus& operator=(const MemoryCanBus&) = delete;

  hal::IoResult send(const hal::CanFrame& frame, hal::Duration deadline) override;
  hal::IoResult receive(hal::CanFrame& frame, hal::Duration timeout) override;
  bool set_filters(std::span<const hal::CanFilter> filters) override;
  hal::CanBusState state() const override;
  hal::CanBusStats stats() const override;
  std::string status() const override;
  std::string uri() const override { return "memory:" + hub_->name(); }

  MemoryCanHub& hub() { return *hub_; }
  std::size_t pending() const;

 private:
  // Called with the hub's lock held.
  void deliver_locked(const hal::CanFrame& frame);

  std::shared_ptr<MemoryCanHub> hub_;
  const hal::Clock& clock_;
  std::size_t queue_limit_;
  std::deque<hal::CanFrame> queue_;  // guarded by hub_->mu_
  std::condition_variable cv_;
  std::vector<hal::CanFilter> filters_;
  hal::CanBusStats stats_;
};

}  // namespace dvlc::drivers
