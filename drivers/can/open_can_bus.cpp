#include "drivers/can/open_can_bus.hpp"

#include <charconv>

#include "drivers/can/memory_can_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "drivers/can/udp_can_bus.hpp"

namespace dvlc::drivers {

OpenedCanBus open_can_bus(std::string_view uri, const hal::Clock& clock) {
  OpenedCanBus r;
  const auto colon = uri.find(':');
  const std::string scheme(uri.substr(0, colon));
  const std::string rest(colon == std::string_view::npos ? std::string_view{} : uri.substr(colon + 1));
  if (colon == std::string_view::npos || rest.empty()) {
    r.status = SetupStatus::failure("CAN bus URI '" + std::string(uri) +
                                    "' must be socketcan:IFNAME, udp:239.x.y.z:PORT or memory:NAME");
    return r;
  }
  if (scheme == "memory") {
    r.bus = std::make_unique<MemoryCanBus>(rest, clock);
    return r;
  }
  if (scheme == "socketcan") {
    r.bus = SocketCanBus::open(rest, clock, r.status);
    return r;
  }
  if (scheme == "udp") {
    const auto c2 = rest.rfind(':');
    unsigned port = 0;
    if (c2 == std::string::npos ||
        std::from_chars(rest.data() + c2 + 1, rest.data() + rest.size(), port).ec != std::errc{} || port == 0 ||
        port > 65535) {
      r.status = SetupStatus::failure("CAN bus URI '" + std::string(uri) + "': expected udp:239.x.y.z:PORT");
      return r;
    }
    r.bus = UdpCanBus::open(rest.substr(0, c2), static_cast<uint16_t>(port), clock, r.status);
    return r;
  }
  r.status = SetupStatus::failure("CAN bus URI '" + std::string(uri) + "': unknown scheme '" + scheme +
                                  "' (socketcan, udp or memory)");
  return r;
}

}  // namespace dvlc::drivers
