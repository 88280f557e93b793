// CanActuators and SimCanDrives built from one CanConfig on a memory bus:
// the wiring the daemon (hal: hardware / sim) and the in-process runner use.
#include <gtest/gtest.h>

#include "drivers/arm/can_actuators.hpp"
#include "hal/manual_clock.hpp"
#include "sim_hal/devices/sim_can_drives.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

TEST(CanActuators, BaseAndArmFromOneConfig) {
  hal::ManualClock clock;
  canopen::CanConfig cfg;
  cfg.bus_uri = "memory:actuators_test";
  cfg.base = canopen::BaseConfig::defaults();
  cfg.arm = canopen::ArmConfig::defaults();
  auto sim = sim::SimCanDrives::open(cfg, clock);
  ASSERT_TRUE(sim.drives) << sim.status.message;
  auto act = CanActuators::open(cfg, clock);
  ASSERT_TRUE(act.actuators) << act.status.message;
  auto step = [&](int n) {
    for (int i = 0; i < n; ++i) {
      clock.advance(5ms);
      sim.drives->step(5ms);
      act.actuators->poll();
    }
  };
  step(200);
  ASSERT_NE(act.actuators->base(), nullptr);
  ASSERT_NE(act.actuators->arm(), nullptr);
  hal::Base& base = *act.actuators->base();
  hal::Arm& arm = *act.actuators->arm();
  EXPECT_EQ(base.state(), hal::ActuatorState::Ready) << act.actuators->status();
  EXPECT_EQ(arm.state(), hal::ActuatorState::Ready);
  base.command(0.25, 0);
  ASSERT_TRUE(arm.command_joints({0, 0.5, 0, 0, 0, 0}));
  arm.set_gripper(true);
  step(400);
  EXPECT_NEAR(sim.drives->wheel(0)->output_velocity(), 2.5, 1e-3);
  EXPECT_NEAR(sim.drives->wheel(1)->output_velocity(), 2.5, 1e-3);
  EXPECT_NEAR(sim.drives->joint(1)->output_position(), 0.5, 1e-3);
  EXPECT_NEAR(arm.joints()[1], 0.5, 1e-3);
  EXPECT_EQ(sim.drives->joint(5)->digital_outputs(), kGripperOutputBit);
  EXPECT_EQ(sim.drives->joint(6), nullptr);
}

TEST(CanActuators, OpenFailsWithTheBusMessage) {
  hal::ManualClock clock;
  canopen::CanConfig cfg;
  cfg.bus_uri = "udp:1.2.3.4:5";
  cfg.base = canopen::BaseConfig::defaults();
  auto act = CanActuators::open(cfg, clock);
  EXPECT_FALSE(act.actuators);
  EXPECT_NE(act.status.message.find("multicast"), std::string::npos);
  cfg.bus_uri = "memory:x";
  cfg.base.reset();
  EXPECT_NE(CanActuators::open(cfg, clock).status.message.find("neither"), std::string::npos);
}

// A daemon's inactive state: configured drives report (the master hears their
// TPDOs) but stay disabled, and a command cannot move them; enable() (the
// daemon's activate) brings them to operation enabled.
TEST(CanActuators, HeldDisabledUntilEnabled) {
  hal::ManualClock clock;
  canopen::CanConfig cfg;
  cfg.bus_uri = "memory:actuators_held";
  cfg.base = canopen::BaseConfig::defaults();
  cfg.arm = canopen::ArmConfig::defaults();
  auto sim = sim::SimCanDrives::open(cfg, clock);
  ASSERT_TRUE(sim.drives) << sim.status.message;
  auto act = CanActuators::open(cfg, clock, /*enable_when_configured=*/false);
  ASSERT_TRUE(act.actuators) << act.status.message;
  auto step = [&](int n) {
    for (int i = 0; i < n; ++i) {
      clock.advance(5ms);
      sim.drives->step(5ms);
      act.actuators->poll();
    }
  };
  step(400);  // 2 s: configuration long done
  CanBase& base = *act.actuators->base();
  CanArm& arm = *act.actuators->arm();
  EXPECT_GT(act.actuators->master().stats().frames_in, 100u) << "the drives report while held";
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(sim.drives->wheel(i)->state() == cia402::State::OperationEnabled) << "wheel " << i << " enabled before enable()";
    EXPECT_EQ(sim.drives->wheel(i)->output_velocity(), 0.0);
  }
  for (int j = 0; j < 6; ++j) EXPECT_FALSE(sim.drives->joint(j)->state() == cia402::State::OperationEnabled) << "joint " << j;
  EXPECT_NE(base.state(), hal::ActuatorState::Moving);
  EXPECT_NE(arm.state(), hal::ActuatorState::Moving);

  act.actuators->enable();
  step(200);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(sim.drives->wheel(i)->state() == cia402::State::OperationEnabled) << act.actuators->status();
  for (int j = 0; j < 6; ++j) EXPECT_TRUE(sim.drives->joint(j)->state() == cia402::State::OperationEnabled) << "joint " << j;
  base.command(0.25, 0);
  step(200);
  EXPECT_NEAR(sim.drives->wheel(0)->output_velocity(), 2.5, 1e-3);
}

// enable() while the drives are still being configured: they go on to
// operation enabled once configured, rather than staying held.
TEST(CanActuators, EnableDuringConfigurationTakesEffectOnceConfigured) {
  hal::ManualClock clock;
  canopen::CanConfig cfg;
  cfg.bus_uri = "memory:actuators_early_enable";
  cfg.base = canopen::BaseConfig::defaults();
  auto sim = sim::SimCanDrives::open(cfg, clock);
  ASSERT_TRUE(sim.drives) << sim.status.message;
  auto act = CanActuators::open(cfg, clock, /*enable_when_configured=*/false);
  ASSERT_TRUE(act.actuators);
  act.actuators->enable();  // nothing configured yet
  for (int i = 0; i < 400; ++i) {
    clock.advance(5ms);
    sim.drives->step(5ms);
    act.actuators->poll();
  }
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(sim.drives->wheel(i)->state() == cia402::State::OperationEnabled) << act.actuators->status();
}
