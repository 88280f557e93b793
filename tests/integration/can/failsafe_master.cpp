// Helper process of the failsafe test: the CANopen master with a CanBase on a
// CAN bus URI (argv[1]), driving forward at argv[2] m/s forever. Prints
// "ENABLED" once both wheel drives are in operation-enabled.
#include <time.h>

#include <cstdio>
#include <cstdlib>

#include "drivers/base/can_base.hpp"
#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/steady_clock.hpp"
#include "drivers/canopen/canopen_master.hpp"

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
    std::fprintf(stderr, "master: %s\n", opened.status.message.c_str());
    return 3;
  }
  canopen::CanopenMaster master(*opened.bus, clock);
  CanBase base(master, canopen::BaseConfig::defaults());
  base.configure(clock.now());
  const double speed = std::atof(argv[2]);
  bool announced = false, reported = false;
  const timespec period{0, 2'000'000};  // 2 ms loop
  for (;;) {
    master.poll(clock.now());
    base.update(clock.now());
    if (base.left().enabled() && base.right().enabled()) {
      base.command(speed, 0.0);
      if (!announced) {
        std::printf("ENABLED\n");
        std::fflush(stdout);
        announced = true;
      }
    } else if (base.state() == hal::ActuatorState::Fault && !reported) {
      // Drives not up yet: the master configures them once their boot-up
      // heartbeat arrives. Say so once.
      std::fprintf(stderr, "master (waiting): %s\n", base.fault().c_str());
      reported = true;
    }
    nanosleep(&period, nullptr);
  }
}
