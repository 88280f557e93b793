#include "drivers/can/can_bus_stats_text.hpp"

#include <cstdio>

namespace dvlc::drivers {

std::string format_can_stats(const hal::CanBusStats& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "tx=%llu rx=%llu errors=%llu dropped=%llu would_block=%llu bus_off=%llu tec=%u rec=%u",
                static_cast<unsigned long long>(s.tx), static_cast<unsigned long long>(s.rx),
                static_cast<unsigned long long>(s.errors), static_cast<unsigned long long>(s.dropped),
                static_cast<unsigned long long>(s.would_block), static_cast<unsigned long long>(s.bus_off_count),
                s.tx_error_counter, s.rx_error_counter);
  return buf;
}

}  // namespace dvlc::drivers
