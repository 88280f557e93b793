#pragma once
// hal::Clock of a daemon against dvlc-world: the sim time of the last tick
// received (0 before the first). Lockstep: it only moves when the world steps.
#include <atomic>

#include "hal/clock.hpp"

namespace dvlc::sim {

class RemoteClock final : public hal::Clock {
 public:
  hal::Time now() const override { return hal::Time(ns_.load(std::memory_order_acquire)); }
  void set(hal::Time t) { ns_.store(t.count(), std::memory_order_release); }

 private:
  std::atomic<int64_t> ns_{0};
};

}  // namespace dvlc::sim
