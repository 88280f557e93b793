#pragma once
// A clock that moves only when told: the virtual clock of the in-process
// runner and of every unit test.
#include "hal/clock.hpp"

namespace dvlc::hal {

class ManualClock final : public Clock {
 public:
  explicit ManualClock(Time start = Time{0}) : now_(start) {}
  Time now() const override { return now_; }
  void advance(Duration d) { now_ += d; }
  void set(Time t) { now_ = t; }

 private:
  Time now_;
};

}  // namespace dvlc::hal
