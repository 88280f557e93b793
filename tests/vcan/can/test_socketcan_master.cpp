// The CANopen master with a CanBase and a CanArm on one vcan0 socket, the
// simulated drives on another, in real time: configure, enable, move,
// heartbeat loss -> quick stop. Runs inside the qemu vcan runner.
#include <gtest/gtest.h>
#include <time.h>

#include <cmath>

#include "drivers/arm/can_arm.hpp"
#include "drivers/base/can_base.hpp"
#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/steady_clock.hpp"
#include "drivers/canopen/canopen_master.hpp"
#include "sim_hal/devices/sim_drive_bus.hpp"
#include "vcan_env.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {
void sleep_ms(int ms) {
  timespec t{0, ms * 1000000L};
  nanosleep(&t, nullptr);
}
}  // namespace

TEST(SocketCanMaster, BaseAndArmOverVcan0) {
  DVLC_REQUIRE_VCAN0();
  SteadyClock clock;
  auto master_bus = open_can_bus("socketcan:vcan0", clock);
  auto drive_bus = open_can_bus("socketcan:vcan0", clock);
  ASSERT_TRUE(master_bus && drive_bus) << master_bus.status.message;
  canopen::CanopenMaster master(*master_bus.bus, clock);
  const auto bcfg = canopen::BaseConfig::defaults();
  const auto acfg = canopen::ArmConfig::defaults();
  CanBase base(master, bcfg);
  CanArm arm(master, acfg);
  sim::SimDriveBus sims(*drive_bus.bus);
  sims.add_base_drives(bcfg);
  sims.add_arm_drives(acfg);
  base.configure(clock.now());
  arm.configure(clock.now());

  bool master_alive = true;
  auto last = clock.now();
  auto cycle = [&] {
    sleep_ms(2);
    const auto now = clock.now();
    sims.step(now - last);
    last = now;
    if (master_alive) {
      master.poll(now);
      base.update(now);
      arm.update(now);
    }
  };
  auto run = [&](hal::Duration d) {
    const auto end = clock.now() + d;
    while (clock.now() < end) cycle();
  };
  auto until = [&](auto pred, hal::Duration d) {
    const auto end = clock.now() + d;
    while (clock.now() < end && !pred()) cycle();
    return pred();
  };

  ASSERT_TRUE(until([&] { return base.left().enabled() && base.right().enabled() &&
                                 arm.state() == hal::ActuatorState::Ready; }, 5s))
      << master.status();
  base.command(0.3, 0.0);
  ASSERT_TRUE(arm.command_joints({0.3, -0.2, 0.4, 0.0, 0.5, -0.1}));
  ASSERT_TRUE(until([&] { return arm.state() == hal::ActuatorState::Ready; }, 5s)) << arm.status();
  run(300ms);
  EXPECT_NEAR(sims.drive(1)->output_velocity(), 3.0, 1e-3);
  EXPECT_NEAR(base.odometry().v, 0.3, 1e-3);
  EXPECT_GT(base.odometry().x, 0.1);
  EXPECT_NEAR(arm.joints()[2], 0.4, 1e-3);
  EXPECT_FALSE(arm.command_joints({0, 0, 0, 0, 0, 7.0}));

  // The master stops (hangs): the drives quick-stop on their own.
  master_alive = false;
  const auto t0 = clock.now();
  ASSERT_TRUE(until([&] { return sims.drive(1)->output_velocity() == 0.0 && sims.drive(2)->output_velocity() == 0.0; },
                    2s));
  const double ms = hal::to_seconds(clock.now() - t0) * 1000;
  std::printf("vcan0: wheels at 0 %.0f ms after the master stopped\n", ms);
  EXPECT_LT(ms, 400.0);
  std::printf("%s\n", master.status().c_str());
}
