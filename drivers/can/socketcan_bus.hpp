#pragma once
// socketcan:IFNAME — a Linux SocketCAN CAN_RAW socket on can0, vcan0, ...
// Id/mask filters, CAN FD when the interface allows it, error frames
// (bus-off, controller state, error counters) folded into state() and
// stats(), kernel receive timestamps (SO_TIMESTAMP) mapped onto the injected
// clock, ENOBUFS (full transmit queue) reported as WouldBlock back-pressure.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "drivers/can/setup_status.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers {

class SocketCanBus final : public hal::CanBus {
 public:
  // Null plus an actionable message when the kernel has no AF_CAN or the
  // interface does not exist or is down.
  static std::unique_ptr<SocketCanBus> open(const std::string& ifname, const hal::Clock& clock, SetupStatus& status);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  hal::IoResult send(const hal::CanFrame& frame, hal::Duration deadline) override;
  hal::IoResult receive(hal::CanFrame& frame, hal::Duration timeout) override;
  bool set_filters(std::span<const hal::CanFilter> filters) override;
  hal::CanBusState state() const override;
  hal::CanBusStats stats() const override;
  std::string status() const override;
  std::string uri() const override { return "socketcan:" + ifname_; }

  bool fd_enabled() const { return fd_enabled_; }
  // Kernel timestamp of the last received frame (CLOCK_REALTIME, ns), 0 if none.
  int64_t last_kernel_timestamp_ns() const { return last_kernel_ts_ns_; }

 private:
  SocketCanBus(const hal::Clock& clock) : clock_(clock) {}
  // One recvmsg without waiting: Ok (data frame), WouldBlock, or Error.
  // Error frames update the state and are not returned.
  hal::IoResult read_one(hal::CanFrame& frame, bool& was_error_frame);

  const hal::Clock& clock_;
  std::string ifname_;
  int fd_ = -1;
  bool fd_enabled_ = false;
  mutable std::mutex mu_;
  hal::CanBusState state_ = hal::CanBusState::ErrorActive;
  hal::CanBusStats stats_;
  std::string last_error_;
  int64_t last_kernel_ts_ns_ = 0;
};

}  // namespace dvlc::drivers
