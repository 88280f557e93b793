#pragma once
// Skips a SocketCAN test with the reason when the kernel has no AF_CAN or
// vcan0 is missing, except inside the qemu vcan runner (DVLC_REQUIRE_VCAN=1),
// where the same condition is a failure.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "drivers/can/socketcan_bus.hpp"
#include "hal/manual_clock.hpp"

namespace dvlc::test {

inline bool vcan_required() {
  const char* v = std::getenv("DVLC_REQUIRE_VCAN");
  return v && std::string(v) == "1";
}

// Empty when vcan0 can be used, else why not.
inline std::string vcan_unavailable_reason() {
  const int s = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) return std::string("kernel has no AF_CAN (") + std::strerror(errno) + "); run under tests/vcan/can/run_in_qemu.sh (ctest -L vcan)";
  ::close(s);
  hal::ManualClock clock;
  drivers::SetupStatus st;
  if (!drivers::SocketCanBus::open("vcan0", clock, st)) return st.message;
  return {};
}

}  // namespace dvlc::test

#define DVLC_REQUIRE_VCAN0()                                           \
  do {                                                                 \
    const std::string why = ::dvlc::test::vcan_unavailable_reason();   \
    if (!why.empty()) {                                                \
      if (::dvlc::test::vcan_required()) FAIL() << why;                \
      GTEST_SKIP() << why;                                             \
    }                                                                  \
  } while (0)
