// memory: bus semantics: every other member receives, filters, injected
// bus-off and frame loss, queue limits, the factory.
#include <gtest/gtest.h>

#include "drivers/can/memory_can_bus.hpp"
#include "drivers/can/open_can_bus.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

TEST(MemoryCanBus, EveryOtherMemberReceives) {
  hal::ManualClock clock(5s);
  MemoryCanBus a("m1", clock), b("m1", clock), c("m1", clock), other("m2", clock);
  const auto f = hal::CanFrame::make(0x123, {1, 2, 3});
  EXPECT_EQ(a.send(f, 0ns), hal::IoResult::Ok);
  hal::CanFrame got;
  EXPECT_EQ(a.receive(got, 0ns), hal::IoResult::WouldBlock);  // not the sender
  ASSERT_EQ(b.receive(got, 0ns), hal::IoResult::Ok);
  EXPECT_EQ(got, f);
  EXPECT_EQ(got.timestamp, 5s);
  ASSERT_EQ(c.receive(got, 0ns), hal::IoResult::Ok);
  EXPECT_EQ(other.receive(got, 0ns), hal::IoResult::WouldBlock);
  EXPECT_EQ(b.receive(got, 1ms), hal::IoResult::Timeout);
  EXPECT_EQ(a.stats().tx, 1u);
  EXPECT_EQ(b.stats().rx, 1u);
  EXPECT_NE(a.status().find("members=3"), std::string::npos);
}

TEST(MemoryCanBus, FiltersSelectIds) {
  hal::ManualClock clock;
  MemoryCanBus a("m3", clock), b("m3", clock);
  const hal::CanFilter flt[] = {{0x180, 0x780, false}};  // TPDO1 of any node
  b.set_filters(flt);
  a.send(hal::CanFrame::make(0x185, {1}), 0ns);
  a.send(hal::CanFrame::make(0x205, {1}), 0ns);
  a.send(hal::CanFrame::make(0x185, {1}, true), 0ns);  // extended: no
  hal::CanFrame got;
  ASSERT_EQ(b.receive(got, 0ns), hal::IoResult::Ok);
  EXPECT_EQ(got.id, 0x185u);
  EXPECT_FALSE(got.extended);
  EXPECT_EQ(b.receive(got, 0ns), hal::IoResult::WouldBlock);
}

TEST(MemoryCanBus, InjectedBusOffAndLoss) {
  hal::ManualClock clock;
  MemoryCanBus a("m4", clock), b("m4", clock);
  a.hub().set_state(hal::CanBusState::BusOff);
  EXPECT_EQ(a.send(hal::CanFrame::make(1, {}), 0ns), hal::IoResult::Error);
  EXPECT_EQ(b.state(), hal::CanBusState::BusOff);
  EXPECT_EQ(b.stats().bus_off_count, 1u);
  a.hub().set_state(hal::CanBusState::ErrorActive);
  a.hub().set_drop_rate(0.5, 42);
  for (int i = 0; i < 1000; ++i) a.send(hal::CanFrame::make(1, {}), 0ns);
  const auto s = b.stats();
  EXPECT_GT(s.dropped, 400u);
  EXPECT_LT(s.dropped, 600u);
  EXPECT_EQ(b.pending() + s.dropped, 1000u);
}

TEST(MemoryCanBus, QueueLimitDrops) {
  hal::ManualClock clock;
  MemoryCanBus a("m5", clock), b("m5", clock, 4);
  for (int i = 0; i < 6; ++i) a.send(hal::CanFrame::make(1, {}), 0ns);
  EXPECT_EQ(b.pending(), 4u);
  EXPECT_EQ(b.stats().dropped, 2u);
}

TEST(OpenCanBus, ParsesUris) {
  hal::ManualClock clock;
  auto m = open_can_bus("memory:factory", clock);
  ASSERT_TRUE(m) << m.status.message;
  EXPECT_EQ(m.bus->uri(), "memory:factory");
  auto bad = open_can_bus("can0", clock);
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.status.message.find("socketcan:IFNAME"), std::string::npos);
  auto bad2 = open_can_bus("serial:ttyS0", clock);
  EXPECT_NE(bad2.status.message.find("unknown scheme"), std::string::npos);
  auto bad3 = open_can_bus("udp:10.0.0.1:20000", clock);
  EXPECT_FALSE(bad3);
  EXPECT_NE(bad3.status.message.find("multicast"), std::string::npos);
  auto bad4 = open_can_bus("udp:239.1.1.1", clock);
  EXPECT_FALSE(bad4);
}
