// The CANopen master and the CiA 402 drive simulator over a memory bus:
// configuration, enable, velocity commands, odometry, quick stop, heartbeat
// loss, command timeout, EMCY faults, refuse-to-enable, lost PDOs, bus-off.
#include <gtest/gtest.h>

#include <cmath>

#include "can_rig.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace dvlc::drivers::canopen;
using dvlc::test::CanRig;
using namespace std::chrono_literals;
namespace c4 = dvlc::drivers::cia402;

TEST(MasterSimDrive, ConfiguresMappingsAndEnables) {
  CanRig rig("ms_enable");
  auto& base = rig.add_base();
  const auto t = rig.run_until([&] { return base.left().enabled() && base.right().enabled(); }, 2s);
  EXPECT_LT(t, 500ms) << rig.master.status();
  auto* d = rig.sims.drive(1);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->state(), c4::State::OperationEnabled);
  EXPECT_EQ(d->nmt_state(), NmtState::Operational);
  EXPECT_EQ(d->mode(), 3);
  const auto& od = d->object_dictionary();
  EXPECT_EQ(od.get(0x1600, 0), 2u);
  EXPECT_EQ(od.get(0x1600, 1), 0x60400010u);
  EXPECT_EQ(od.get(0x1600, 2), 0x60FF0020u);
  EXPECT_EQ(od.get(0x1A00, 2), 0x606C0020u);
  EXPECT_EQ(od.get(0x1400, 1), 0x201u);
  EXPECT_EQ(od.get(0x1016, 1), (127u << 16) | 300u);
  EXPECT_EQ(od.get(0x1400, 5), 250u);
  EXPECT_EQ(base.state(), hal::ActuatorState::Ready);
  EXPECT_EQ(rig.master.sdo().stats().aborted, 0u);
}

TEST(MasterSimDrive, VelocityCommandTurnsTheWheelsAndOdometryFollows) {
  CanRig rig("ms_velocity");
  auto cfg = BaseConfig::defaults();
  auto& base = rig.add_base(cfg);
  rig.run(500ms);
  base.command(0.5, 0.0);
  rig.run(2s);
  auto* l = rig.sims.drive(1);
  auto* r = rig.sims.drive(2);
  EXPECT_NEAR(l->output_velocity(), 0.5 / cfg.wheel_radius, 1e-3);
  EXPECT_NEAR(r->output_velocity(), 0.5 / cfg.wheel_radius, 1e-3);  // inverted motor, same wheel direction
  EXPECT_LT(r->object_dictionary().get_signed(0x606C, 0), 0) << "the right motor turns the other way";
  EXPECT_NEAR(base.odometry().v, 0.5, 1e-3);
  EXPECT_EQ(base.state(), hal::ActuatorState::Moving);
  // Ramp at 20 rad/s^2 to 5 rad/s takes 0.25 s: distance ~ 0.5 * (2 - 0.125) m.
  EXPECT_NEAR(base.odometry().x, 0.5 * (2.0 - 0.125), 0.03);
  EXPECT_NEAR(base.odometry().y, 0.0, 1e-6);
  // Turning on the spot.
  base.command(0.0, 1.0);
  rig.run(1s);
  EXPECT_NEAR(base.odometry().omega, 1.0, 1e-2);
  EXPECT_NEAR(l->output_velocity(), -1.0 * cfg.track_width / 2 / cfg.wheel_radius, 1e-2);
}

TEST(MasterSimDrive, StopIsAQuickStopAndCommandResumes) {
  CanRig rig("ms_stop");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(1.0, 0.0);
  rig.run(1500ms);
  base.stop();
  rig.run(150ms);  // 10 rad/s at 150 rad/s^2 stops within 70 ms
  EXPECT_EQ(rig.sims.drive(1)->state(), c4::State::QuickStopActive);
  EXPECT_EQ(rig.sims.drive(1)->output_velocity(), 0.0);
  EXPECT_EQ(base.state(), hal::ActuatorState::Ready);
  base.command(0.3, 0.0);
  rig.run(1s);
  EXPECT_EQ(rig.sims.drive(1)->state(), c4::State::OperationEnabled);
  EXPECT_NEAR(rig.sims.drive(1)->output_velocity(), 3.0, 1e-3);
}

TEST(MasterSimDrive, HeartbeatLossQuickStopsTheDrives) {
  CanRig rig("ms_heartbeat");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(1.0, 0.0);
  rig.run(1500ms);
  ASSERT_NEAR(rig.sims.drive(1)->output_velocity(), 10.0, 1e-3);
  rig.master_alive = false;  // the master process hangs
  hal::Duration t{0};
  while (t < 1s && (rig.sims.drive(1)->output_velocity() != 0 || rig.sims.drive(2)->output_velocity() != 0)) {
    rig.step(1ms);
    t += 1ms;
  }
  std::printf("heartbeat loss -> wheels at 0 after %.0f ms (sim time)\n", hal::to_seconds(t) * 1000);
  // Last heartbeat up to 100 ms before the hang, 300 ms timeout, ~67 ms ramp.
  EXPECT_LT(t, 400ms);
  auto* d = rig.sims.drive(1);
  EXPECT_EQ(d->state(), c4::State::QuickStopActive);
  EXPECT_GE(d->stats().heartbeat_timeouts + d->stats().command_timeouts, 1u);
  EXPECT_FALSE(d->last_stop_reason().empty());
  // The master comes back: it sees the drive left operation-enabled (EMCY),
  // reports a fault, and a new command re-enables.
  rig.master_alive = true;
  rig.run(100ms);
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault);
  EXPECT_FALSE(base.fault().empty());
  base.command(0.2, 0.0);
  rig.run(1s);
  EXPECT_EQ(d->state(), c4::State::OperationEnabled);
  EXPECT_NEAR(d->output_velocity(), 2.0, 1e-3);
}

TEST(MasterSimDrive, CommandTimeoutQuickStopsWhenOnlyHeartbeatsArrive) {
  CanRig rig("ms_cmd_timeout");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(1.0, 0.0);
  rig.run(1s);
  // Heartbeats keep coming (from a second, healthy master node), RPDOs stop.
  rig.master_alive = false;
  MemoryCanBus hb_bus("ms_cmd_timeout", rig.clock);
  hal::Duration t{0};
  for (; t < 1s && rig.sims.drive(1)->output_velocity() != 0; t += 5ms) {
    if ((t.count() / 1000000) % 100 == 0) hb_bus.send(encode_heartbeat(127, NmtState::Operational), 0ns);
    rig.step(5ms);
  }
  EXPECT_LT(t, 400ms);
  EXPECT_EQ(rig.sims.drive(1)->stats().command_timeouts, 1u);
  EXPECT_EQ(rig.sims.drive(1)->stats().heartbeat_timeouts, 0u);
  EXPECT_NE(rig.sims.drive(1)->last_stop_reason().find("RPDO"), std::string::npos);
}

TEST(MasterSimDrive, EmcyFaultIsReportedAndReset) {
  CanRig rig("ms_emcy");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(0.5, 0.0);
  rig.run(500ms);
  rig.sims.drive(2)->inject_emcy(0x2310);  // continuous over-current
  rig.run(50ms);
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault);
  EXPECT_NE(base.fault().find("node 2"), std::string::npos) << base.fault();
  EXPECT_NE(base.fault().find("0x2310"), std::string::npos) << base.fault();
  rig.run(300ms);
  EXPECT_EQ(rig.sims.drive(2)->output_velocity(), 0.0);
  base.command(0.5, 0.0);  // fault reset, re-enable
  rig.run(1s);
  EXPECT_EQ(rig.sims.drive(2)->state(), c4::State::OperationEnabled);
  EXPECT_EQ(base.state(), hal::ActuatorState::Moving);
}

TEST(MasterSimDrive, RefusingDriveTimesOutEnabling) {
  CanRig rig("ms_refuse");
  auto cfg = BaseConfig::defaults();
  cfg.left.enable_timeout = 500ms;
  auto& base = rig.add_base(cfg);
  rig.sims.drive(1)->set_refuse_enable(true);
  rig.run(1s);
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault);
  EXPECT_NE(base.fault().find("stuck in switched-on"), std::string::npos) << base.fault();
  EXPECT_TRUE(base.right().enabled());
}

TEST(MasterSimDrive, LostPdosAreTolerated) {
  CanRig rig("ms_loss");
  auto& base = rig.add_base();
  rig.sims.drive(1)->set_pdo_drop_rate(0.3);
  rig.run(1s);
  base.command(0.4, 0.0);
  rig.run(2s);
  EXPECT_GT(rig.sims.drive(1)->stats().pdo_dropped, 10u);
  EXPECT_NEAR(rig.sims.drive(1)->output_velocity(), 4.0, 1e-3);
  EXPECT_EQ(rig.sims.drive(1)->state(), c4::State::OperationEnabled);
}

TEST(MasterSimDrive, BusOffDriveStopsAndIsDeclaredLost) {
  CanRig rig("ms_busoff");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(0.5, 0.0);
  rig.run(1s);
  rig.sims.drive(1)->set_bus_off(true);
  rig.run(500ms);
  EXPECT_EQ(rig.sims.drive(1)->output_velocity(), 0.0);  // deaf: heartbeat timeout
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault);
  EXPECT_NE(base.fault().find("heartbeat lost"), std::string::npos) << base.fault();
  EXPECT_EQ(rig.master.stats().nodes_lost, 1u);
}

TEST(MasterSimDrive, SdoAbortFromTheDriveFailsConfiguration) {
  CanRig rig("ms_abort");
  auto cfg = BaseConfig::defaults();
  auto& base = rig.add_base(cfg);
  (void)base;
  // A drive that is not CiA 402 (no 0x6060): emulate by a node nobody answers.
  DriveConfig ghost = cfg.left;
  ghost.node = 9;
  auto& d = rig.master.add_drive(ghost);
  d.configure(rig.clock.now());
  rig.run(300ms);
  EXPECT_TRUE(d.fault());
  EXPECT_NE(d.fault_text().find("no answer within 100 ms"), std::string::npos) << d.fault_text();
  // A bad value: the drive answers with an abort and its text surfaces.
  bool done = false;
  SdoResult res;
  rig.master.sdo().write(1, 0x6060, 0, 7, 1, [&](const SdoResult& r) { res = r, done = true; });
  rig.run(50ms);
  ASSERT_TRUE(done);
  EXPECT_EQ(res.abort_code, 0x06090030u);
  EXPECT_NE(res.error.find("invalid value"), std::string::npos);
  rig.master.sdo().write(1, 0x6041, 0, 7, 2, [&](const SdoResult& r) { res = r; });
  rig.run(50ms);
  EXPECT_EQ(res.abort_code, 0x06010002u);
  rig.master.sdo().read(1, 0x2345, 0, [&](const SdoResult& r) { res = r; });
  rig.run(50ms);
  EXPECT_EQ(res.abort_code, 0x06020000u);
}

TEST(MasterSimDrive, StatusLinesArePrintable) {
  CanRig rig("ms_status");
  rig.add_base();
  rig.run(500ms);
  const auto s = rig.master.status();
  EXPECT_NE(s.find("canopen master node 127"), std::string::npos);
  EXPECT_NE(s.find("memory:ms_status"), std::string::npos);
  EXPECT_NE(s.find("operation-enabled"), std::string::npos) << s;
  EXPECT_NE(rig.sims.status().find("sim drive 1"), std::string::npos);
}

TEST(MasterSimDrive, LateDriveIsConfiguredWhenItsHeartbeatAppears) {
  CanRig rig("ms_late");
  auto cfg = BaseConfig::defaults();
  CanBase base(rig.master, cfg);
  base.configure(rig.clock.now());
  rig.run(400ms);  // nobody answers: configuration times out
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault);
  rig.sims.add_base_drives(cfg);  // the drives power up late
  rig.run(500ms);
  EXPECT_TRUE(base.left().enabled()) << rig.master.status();
  EXPECT_TRUE(base.right().enabled());
  EXPECT_EQ(base.left().stats().config_retries, 1u);
}
