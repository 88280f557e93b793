#pragma once
// Shared formatting of hal::CanBusStats for the status() lines of the backends.
#include <string>

#include "hal/can_bus.hpp"

namespace dvlc::drivers {

std::string format_can_stats(const hal::CanBusStats& s);

}  // namespace dvlc::drivers
