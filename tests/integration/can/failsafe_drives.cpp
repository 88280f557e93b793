// Helper process of the failsafe test: the two simulated wheel drives of the
// base on a CAN bus URI (argv[1]), stepped every millisecond of real time.
// Prints "TURNING" once both wheels turn at the commanded speed. Reads one
// line from stdin: the CLOCK_MONOTONIC time (ns) at which the master was
// killed; then prints "STOP_TIME_MS <ms>" when both wheels are at 0 (or
// "NO_STOP" after 2 s) and exits.
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/steady_clock.hpp"
#include "sim_hal/devices/sim_drive_bus.hpp"

using namespace dvlc;
using namespace dvlc::drivers;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s BUS_URI SPEED\n", argv[0]);
    return 2;
  }
  SteadyClock clock;
  auto opened = open_can_bus(argv[1], clock);
  if (!opened) {
    std::fprintf(stderr, "drives: %s\n", opened.status.message.c_str());
    return 3;
  }
  const auto cfg = canopen::BaseConfig::defaults();
  const double wheel = std::atof(argv[2]) / cfg.wheel_radius;
  sim::SimDriveBus drives(*opened.bus);
  drives.add_base_drives(cfg);
  bool turning = false;
  int64_t kill_ns = 0;
  std::string line;
  int64_t last = monotonic_ns();
  const int64_t start = last;
  const timespec period{0, 1'000'000};
  for (;;) {
    const int64_t now = monotonic_ns();
    drives.step(hal::Duration(now - last));
    last = now;
    const double vl = drives.at(0).output_velocity(), vr = drives.at(1).output_velocity();
    if (!turning && std::abs(vl - wheel) < 1e-3 && std::abs(vr - wheel) < 1e-3) {
      turning = true;
      std::printf("TURNING %.3f %.3f\n", vl, vr);
      std::fflush(stdout);
    }
    if (kill_ns == 0) {
      pollfd p{0, POLLIN, 0};
      if (::poll(&p, 1, 0) > 0) {
        char c;
        while (::read(0, &c, 1) == 1 && c != '\n') line += c;
        kill_ns = std::atoll(line.c_str());
        if (kill_ns == 0) return 5;  // stdin closed: the test gave up
      }
    } else if (vl == 0.0 && vr == 0.0) {
      std::printf("STOP_TIME_MS %.1f\n", (now - kill_ns) / 1e6);
      std::printf("REASON %s\n", drives.at(0).last_stop_reason().c_str());
      std::fflush(stdout);
      return 0;
    } else if (now - kill_ns > 2'000'000'000) {
      std::printf("NO_STOP %s\n", drives.status().c_str());
      std::fflush(stdout);
      return 1;
    }
    if (now - start > 60'000'000'000LL) return 6;  // never run away
    nanosleep(&period, nullptr);
  }
}
