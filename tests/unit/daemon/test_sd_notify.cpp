// The systemd notify protocol without systemd: the test binds the datagram
// socket itself and points NOTIFY_SOCKET at it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

#include "drivers/can/steady_clock.hpp"
#include "hal/manual_clock.hpp"
#include "onboard/daemon/sd_notify.hpp"
#include "onboard/daemon/watchdog.hpp"
#include "tests/unit/daemon/notify_listener.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {
std::string unique(const std::string& base) { return base + std::to_string(::getpid()); }
size_t count(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<size_t>(std::count(v.begin(), v.end(), s));
}
}  // namespace

TEST(SdNotify, DisabledWithoutNotifySocket) {
  ::unsetenv("NOTIFY_SOCKET");
  auto n = SdNotifier::from_environment();
  EXPECT_FALSE(n.enabled());
  EXPECT_EQ(n.ready(), NotifyResult::Disabled);
  EXPECT_EQ(n.watchdog(), NotifyResult::Disabled);
}

TEST(SdNotify, ReadyStatusStoppingToAnAbstractSocket) {
  test::NotifyListener sd(unique("@dvlc-notify-test-"));
  ASSERT_TRUE(sd.ok());
  ::setenv("NOTIFY_SOCKET", sd.name().c_str(), 1);
  auto n = SdNotifier::from_environment(/*unset_environment=*/true);
  EXPECT_EQ(std::getenv("NOTIFY_SOCKET"), nullptr);
  ASSERT_TRUE(n.enabled());
  EXPECT_EQ(n.ready("inactive: buses up"), NotifyResult::Sent);
  EXPECT_EQ(n.status("active"), NotifyResult::Sent);
  EXPECT_EQ(n.watchdog(), NotifyResult::Sent);
  EXPECT_EQ(n.stopping(), NotifyResult::Sent);
  const auto msgs = sd.drain(200ms);
  ASSERT_EQ(msgs.size(), 4u);
  EXPECT_EQ(msgs[0], "READY=1\nSTATUS=inactive: buses up");
  EXPECT_EQ(msgs[1], "STATUS=active");
  EXPECT_EQ(msgs[2], "WATCHDOG=1");
  EXPECT_EQ(msgs[3], "STOPPING=1");
  EXPECT_EQ(n.stats().sent, 4u);
}

TEST(SdNotify, PathSocketAndErrors) {
  const std::string path = "/tmp/" + unique("dvlc-notify-") + ".sock";
  test::NotifyListener sd(path);
  ASSERT_TRUE(sd.ok());
  SdNotifier n(path);
  EXPECT_EQ(n.ready(), NotifyResult::Sent);
  EXPECT_EQ(sd.drain(200ms), std::vector<std::string>{"READY=1"});
  SdNotifier gone("/tmp/" + unique("dvlc-no-such-socket-"));
  EXPECT_EQ(gone.ready(), NotifyResult::Error);
  EXPECT_NE(gone.stats().last_error.find("sendto"), std::string::npos);
  SdNotifier relative("relative/path");
  EXPECT_FALSE(relative.enabled());
}

TEST(SdNotify, WatchdogPeriodFromEnvironment) {
  ::unsetenv("WATCHDOG_PID");
  ::setenv("WATCHDOG_USEC", "5000000", 1);
  EXPECT_EQ(watchdog_period_from_environment(), hal::Duration(5s));
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  EXPECT_EQ(watchdog_period_from_environment(), hal::Duration(5s));
  ::setenv("WATCHDOG_PID", "1", 1);  // meant for another process
  EXPECT_FALSE(watchdog_period_from_environment().has_value());
  ::unsetenv("WATCHDOG_PID");
  ::setenv("WATCHDOG_USEC", "zero", 1);
  EXPECT_FALSE(watchdog_period_from_environment().has_value());
  ::unsetenv("WATCHDOG_USEC");
  EXPECT_FALSE(watchdog_period_from_environment().has_value());
}

// Manual clock: pings at half the period while both checks are fresh; none
// while the control loop is stalled; back when it beats again.
TEST(Watchdog, PingsAtHalfPeriodOnlyWhileHealthy) {
  test::NotifyListener sd(unique("@dvlc-wd-test-"));
  ASSERT_TRUE(sd.ok());
  SdNotifier n(sd.name());
  hal::ManualClock clock(0s);
  Heartbeat loop, can_rx;
  Watchdog wd(n, clock, 1s);  // WatchdogSec=1 -> ping every 500 ms
  wd.add_check("control_loop", loop, 300ms);
  wd.add_check("can_rx", can_rx, 300ms);
  EXPECT_EQ(wd.ping_interval(), hal::Duration(500ms));

  int pings = 0;
  for (int i = 0; i < 40; ++i) {  // 4 s in 100 ms ticks, everything beating
    loop.beat(clock.now());
    can_rx.beat(clock.now());
    if (wd.tick().pinged) ++pings;
    clock.advance(100ms);
  }
  EXPECT_EQ(pings, 8);  // t = 0, 0.5, ..., 3.5
  EXPECT_EQ(count(sd.drain(200ms), "WATCHDOG=1"), 8u);

  // The control loop stalls; the CAN receive path keeps going.
  int stalled_pings = 0;
  WatchdogTick last;
  for (int i = 0; i < 30; ++i) {
    can_rx.beat(clock.now());
    last = wd.tick();
    if (last.pinged) ++stalled_pings;
    clock.advance(100ms);
  }
  // Fresh for the first 300 ms after the last beat: at most one more ping.
  EXPECT_LE(stalled_pings, 1);
  EXPECT_FALSE(last.healthy);
  EXPECT_NE(last.stale.find("control_loop"), std::string::npos) << last.stale;
  const auto msgs = sd.drain(200ms);
  EXPECT_LE(count(msgs, "WATCHDOG=1"), 1u);
  EXPECT_TRUE(std::any_of(msgs.begin(), msgs.end(), [](const std::string& m) {
    return m.rfind("STATUS=unhealthy", 0) == 0 && m.find("control_loop") != std::string::npos;
  }));
  EXPECT_EQ(wd.stats().stalls, 1u);
  EXPECT_GT(wd.stats().withheld, 0u);

  // Recovered.
  loop.beat(clock.now());
  can_rx.beat(clock.now());
  EXPECT_TRUE(wd.tick().pinged);
  const auto back = sd.drain(200ms);
  EXPECT_EQ(count(back, "STATUS=healthy again"), 1u);
  EXPECT_EQ(count(back, "WATCHDOG=1"), 1u);
}

TEST(Watchdog, NeverBeatenCheckGoesStaleAfterItsLimit) {
  SdNotifier n("");  // disabled: logic only
  hal::ManualClock clock(10s);
  Heartbeat can_rx;
  Watchdog wd(n, clock, 2s);
  wd.add_check("can_rx", can_rx, 500ms);
  EXPECT_TRUE(wd.tick().healthy);
  clock.advance(600ms);
  const auto t = wd.tick();
  EXPECT_FALSE(t.healthy);
  EXPECT_NE(t.stale.find("no beat since start"), std::string::npos);
}

// Real time, ~1.2 s: the watchdog's own thread pings every ~100 ms while a
// "control loop" thread beats, and stops within the check's limit when it stalls.
TEST(Watchdog, RealTimeThreadStopsPingingWhenTheLoopStalls) {
  test::NotifyListener sd(unique("@dvlc-wd-rt-"));
  ASSERT_TRUE(sd.ok());
  ::setenv("NOTIFY_SOCKET", sd.name().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "200000", 1);
  ::unsetenv("WATCHDOG_PID");
  auto n = SdNotifier::from_environment();
  const auto period = watchdog_period_from_environment();
  ASSERT_TRUE(period.has_value());
  drivers::SteadyClock clock;
  Heartbeat loop;
  loop.beat(clock.now());
  Watchdog wd(n, clock, *period);
  wd.add_check("control_loop", loop, 150ms);
  std::atomic<bool> run{true}, stall{false};
  std::thread control([&] {
    while (run) {
      if (!stall) loop.beat(clock.now());
      std::this_thread::sleep_for(10ms);
    }
  });
  wd.start();
  std::this_thread::sleep_for(600ms);
  const auto healthy = sd.drain();
  stall = true;
  std::this_thread::sleep_for(200ms);  // > limit: stale from here on
  sd.drain();
  std::this_thread::sleep_for(400ms);
  const auto stalled = sd.drain();
  run = false;
  control.join();
  wd.stop();
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  // ~6 pings in 600 ms at a 100 ms interval (scheduling jitter allowed).
  EXPECT_GE(count(healthy, "WATCHDOG=1"), 4u);
  EXPECT_LE(count(healthy, "WATCHDOG=1"), 8u);
  EXPECT_EQ(count(stalled, "WATCHDOG=1"), 0u);
}
