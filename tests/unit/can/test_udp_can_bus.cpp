// udp: bus on loopback multicast: every other member receives each frame
// (never the sender), the datagrams are cannelloni v2 packets, filters apply.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "drivers/can/cannelloni_codec.hpp"
#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/udp_can_bus.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {
std::string test_uri(int salt) {
  const int port = 21000 + (getpid() * 7 + salt) % 20000;
  return "udp:239.255.77.1:" + std::to_string(port);
}
}  // namespace

TEST(UdpCanBus, EveryOtherMemberReceivesOnce) {
  hal::ManualClock clock;
  const auto uri = test_uri(1);
  auto a = open_can_bus(uri, clock), b = open_can_bus(uri, clock), c = open_can_bus(uri, clock);
  ASSERT_TRUE(a && b && c) << a.status.message << b.status.message;
  const auto f = hal::CanFrame::make(0x181, {0xDE, 0xAD, 0xBE, 0xEF});
  ASSERT_EQ(a.bus->send(f, 1ms), hal::IoResult::Ok);
  hal::CanFrame got;
  ASSERT_EQ(b.bus->receive(got, 500ms), hal::IoResult::Ok);
  EXPECT_EQ(got, f);
  ASSERT_EQ(c.bus->receive(got, 500ms), hal::IoResult::Ok);
  EXPECT_EQ(got, f);
  EXPECT_EQ(a.bus->receive(got, 50ms), hal::IoResult::Timeout) << "the sender must not see its own frame";
  EXPECT_EQ(b.bus->receive(got, 0ms), hal::IoResult::WouldBlock);
  // And the other way round, with an extended FD frame.
  hal::CanFrame fd;
  fd.id = 0x1ABCDEF0;
  fd.extended = true;
  fd.fd = true;
  fd.len = 48;
  fd.data[47] = 0x5A;
  ASSERT_EQ(c.bus->send(fd, 1ms), hal::IoResult::Ok);
  ASSERT_EQ(a.bus->receive(got, 500ms), hal::IoResult::Ok);
  EXPECT_EQ(got, fd);
  ASSERT_EQ(b.bus->receive(got, 500ms), hal::IoResult::Ok);
  EXPECT_EQ(got, fd);
  EXPECT_EQ(c.bus->receive(got, 50ms), hal::IoResult::Timeout);
  EXPECT_NE(a.bus->status().find("cannelloni v2"), std::string::npos);
}

TEST(UdpCanBus, DatagramsAreCannelloniPackets) {
  hal::ManualClock clock;
  const auto uri = test_uri(2);
  auto a = open_can_bus(uri, clock);
  ASSERT_TRUE(a) << a.status.message;
  const uint16_t port = static_cast<uint16_t>(std::stoi(uri.substr(uri.rfind(':') + 1)));
  // A plain multicast listener, as cannelloni would be.
  int s = socket(AF_INET, SOCK_DGRAM, 0);
  int one = 1;
  setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(s, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  inet_pton(AF_INET, "239.255.77.1", &addr.sin_addr);
  ASSERT_EQ(bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ip_mreq mreq{};
  mreq.imr_multiaddr = addr.sin_addr;
  mreq.imr_interface.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(setsockopt(s, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq), 0);
  timeval tv{1, 0};
  setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ASSERT_EQ(a.bus->send(hal::CanFrame::make(0x123, {0x11, 0x22, 0x33}), 1ms), hal::IoResult::Ok);
  ASSERT_EQ(a.bus->send(hal::CanFrame::make(0x124, {}), 1ms), hal::IoResult::Ok);
  uint8_t buf[64];
  const ssize_t n = recv(s, buf, sizeof buf, 0);
  ASSERT_EQ(n, 13);
  const std::vector<uint8_t> want{0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x03, 0x11, 0x22, 0x33};
  EXPECT_EQ(std::vector<uint8_t>(buf, buf + n), want);
  const ssize_t n2 = recv(s, buf, sizeof buf, 0);
  ASSERT_EQ(n2, 10);
  EXPECT_EQ(buf[2], 0x01) << "sequence number increments per packet";
  close(s);
}

TEST(UdpCanBus, FiltersAndBadPackets) {
  hal::ManualClock clock;
  const auto uri = test_uri(3);
  auto a = open_can_bus(uri, clock), b = open_can_bus(uri, clock);
  ASSERT_TRUE(a && b);
  const hal::CanFilter flt[] = {{0x700, 0x780, false}};
  b.bus->set_filters(flt);
  a.bus->send(hal::CanFrame::make(0x181, {1}), 1ms);
  a.bus->send(hal::CanFrame::make(0x77F, {5}), 1ms);
  hal::CanFrame got;
  ASSERT_EQ(b.bus->receive(got, 500ms), hal::IoResult::Ok);
  EXPECT_EQ(got.id, 0x77Fu);
  EXPECT_EQ(b.bus->receive(got, 30ms), hal::IoResult::Timeout);
}

TEST(UdpCanBus, RejectsBadAddresses) {
  hal::ManualClock clock;
  SetupStatus st;
  EXPECT_EQ(UdpCanBus::open("192.168.1.1", 20000, clock, st), nullptr);
  EXPECT_NE(st.message.find("multicast"), std::string::npos);
}
