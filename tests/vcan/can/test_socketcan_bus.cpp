// The SocketCAN backend on vcan0: frames between two CAN_RAW sockets (not to
// the sender), id/mask filters, CAN FD, kernel timestamps, back-pressure.
// Skips with the reason where there is no AF_CAN or no vcan0; runs inside
// the qemu vcan runner (ctest -L vcan).
#include <gtest/gtest.h>

#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "hal/manual_clock.hpp"
#include "vcan_env.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

TEST(SocketCanOpen, FailsWithAnActionableMessage) {
  hal::ManualClock clock;
  SetupStatus st;
  auto bus = SocketCanBus::open("nosuchcan7", clock, st);
  EXPECT_EQ(bus, nullptr);
  EXPECT_FALSE(st.ok);
  // Either the kernel lacks AF_CAN, or the interface is missing: both say what to do.
  const bool no_af = st.message.find("AF_CAN") != std::string::npos && st.message.find("modprobe") != std::string::npos;
  const bool no_if = st.message.find("interface not found") != std::string::npos &&
                     st.message.find("ip link add dev nosuchcan7 type vcan") != std::string::npos;
  EXPECT_TRUE(no_af || no_if) << st.message;
  auto via_uri = open_can_bus("socketcan:nosuchcan7", clock);
  EXPECT_FALSE(via_uri);
  EXPECT_FALSE(via_uri.status.message.empty());
}

TEST(SocketCan, FramesReachEveryOtherSocket) {
  DVLC_REQUIRE_VCAN0();
  hal::ManualClock clock(1s);
  auto a = open_can_bus("socketcan:vcan0", clock), b = open_can_bus("socketcan:vcan0", clock),
       c = open_can_bus("socketcan:vcan0", clock);
  ASSERT_TRUE(a && b && c) << a.status.message;
  const auto f = hal::CanFrame::make(0x123, {1, 2, 3, 4, 5, 6, 7, 8});
  ASSERT_EQ(a.bus->send(f, 1ms), hal::IoResult::Ok);
  hal::CanFrame got;
  ASSERT_EQ(b.bus->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got, f);
  ASSERT_EQ(c.bus->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got, f);
  EXPECT_EQ(a.bus->receive(got, 20ms), hal::IoResult::Timeout);
  EXPECT_EQ(b.bus->receive(got, 0ms), hal::IoResult::WouldBlock);
  auto e = hal::CanFrame::make(0x1ABCDE01, {0xAA}, true);
  e.rtr = false;
  ASSERT_EQ(b.bus->send(e, 1ms), hal::IoResult::Ok);
  ASSERT_EQ(a.bus->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got, e);
  EXPECT_TRUE(got.extended);
  EXPECT_EQ(a.bus->stats().rx, 1u);
  EXPECT_EQ(a.bus->state(), hal::CanBusState::ErrorActive);
  EXPECT_NE(a.bus->status().find("socketcan:vcan0"), std::string::npos);
}

TEST(SocketCan, KernelFiltersAndTimestamps) {
  DVLC_REQUIRE_VCAN0();
  hal::ManualClock clock(10s);
  SetupStatus st;
  auto a = SocketCanBus::open("vcan0", clock, st);
  auto b = SocketCanBus::open("vcan0", clock, st);
  ASSERT_TRUE(a && b) << st.message;
  const hal::CanFilter flt[] = {{0x580, 0x780, false}, {0x18FF0000, 0x1FFF0000, true}};
  ASSERT_TRUE(b->set_filters(flt));
  a->send(hal::CanFrame::make(0x605, {1}), 1ms);            // no
  a->send(hal::CanFrame::make(0x585, {2}), 1ms);            // yes
  a->send(hal::CanFrame::make(0x585, {3}, true), 1ms);      // extended 0x585: no
  a->send(hal::CanFrame::make(0x18FF1234, {4}, true), 1ms); // yes
  hal::CanFrame got;
  ASSERT_EQ(b->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got.id, 0x585u);
  EXPECT_EQ(got.data[0], 2);
  EXPECT_NE(b->last_kernel_timestamp_ns(), 0) << "SO_TIMESTAMP delivered no timestamp";
  EXPECT_LE(got.timestamp, 10s);
  EXPECT_GT(got.timestamp, 9s);
  ASSERT_EQ(b->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got.id, 0x18FF1234u);
  EXPECT_EQ(b->receive(got, 20ms), hal::IoResult::Timeout);
}

TEST(SocketCan, CanFdWhenTheMtuAllows) {
  DVLC_REQUIRE_VCAN0();
  hal::ManualClock clock;
  SetupStatus st;
  auto a = SocketCanBus::open("vcan0", clock, st);
  auto b = SocketCanBus::open("vcan0", clock, st);
  ASSERT_TRUE(a && b);
  hal::CanFrame fd;
  fd.id = 0x321;
  fd.fd = true;
  fd.brs = true;
  fd.len = 64;
  for (int i = 0; i < 64; ++i) fd.data[i] = static_cast<uint8_t>(i * 3);
  const auto r = a->send(fd, 1ms);
  if (r != hal::IoResult::Ok) GTEST_SKIP() << "vcan0 MTU is not 72 (ip link set vcan0 mtu 72): " << a->status();
  hal::CanFrame got;
  ASSERT_EQ(b->receive(got, 200ms), hal::IoResult::Ok);
  EXPECT_EQ(got, fd);
}

TEST(SocketCan, BurstIsBackPressureNotError) {
  DVLC_REQUIRE_VCAN0();
  hal::ManualClock clock;
  SetupStatus st;
  auto a = SocketCanBus::open("vcan0", clock, st);
  ASSERT_TRUE(a);
  // vcan never runs out of transmit buffer for a few thousand frames; every
  // send must be Ok or WouldBlock, never Error.
  int errors = 0;
  for (int i = 0; i < 5000; ++i)
    if (a->send(hal::CanFrame::make(0x7FF, {static_cast<uint8_t>(i)}), 0ms) == hal::IoResult::Error) ++errors;
  EXPECT_EQ(errors, 0) << a->status();
  EXPECT_EQ(a->stats().tx + a->stats().would_block, 5000u);
}
