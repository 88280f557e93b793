#pragma once
// Opens a CAN bus from the URI of a robot's YAML:
//   socketcan:can0 | socketcan:vcan0   Linux SocketCAN (CAN_RAW)
//   udp:239.x.y.z:PORT                 UDP multicast on loopback, cannelloni v2
//   memory:NAME                        in-process bus
#include <memory>
#include <string>
#include <string_view>

#include "drivers/can/setup_status.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers {

struct OpenedCanBus {
  std::unique_ptr<hal::CanBus> bus;  // null on failure
  SetupStatus status;
  explicit operator bool() const { return bus != nullptr; }
};

OpenedCanBus open_can_bus(std::string_view uri, const hal::Clock& clock);

}  // namespace dvlc::drivers
