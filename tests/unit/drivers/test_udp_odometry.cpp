// External odometry over UDP: the datagram codec and the staleness limit, on loopback.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>

#include "drivers/odometry/odometry_datagram.hpp"
#include "drivers/odometry/udp_pose_source.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {

class Sender {
 public:
  explicit Sender(uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  ~Sender() { ::close(fd_); }
  void send(std::span<const uint8_t> b) { ASSERT_EQ(::send(fd_, b.data(), b.size(), 0), ssize_t(b.size())); }
  void pose(uint32_t seq, double x, double y = 0, double z = 0, double yaw = 0) {
    const auto b = odometry::encode({seq, 123, {x, y, z, yaw}});
    send(b);
  }

 private:
  int fd_ = -1;
};

// Reads until `pred` holds or ~1 s passed.
template <class F>
std::optional<hal::PoseStamped> read_until(UdpPoseSource& src, F pred) {
  for (int i = 0; i < 100; ++i) {
    src.wait_readable(10ms);
    auto p = src.latest();
    if (pred(p)) return p;
  }
  return src.latest();
}

}  // namespace

TEST(OdometryDatagram, LayoutIsLittleEndianAndDocumented) {
  const auto b = odometry::encode({0x01020304, -2, {1.5, -2.0, 0.25, 3.0}});
  ASSERT_EQ(b.size(), 52u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "DVOD");
  EXPECT_EQ(b[4], 1);  // version 1 LE
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[8], 0x04);  // seq LE
  EXPECT_EQ(b[11], 0x01);
  EXPECT_EQ(b[12], 0xFE);  // time_ns = -2
  EXPECT_EQ(b[19], 0xFF);
  // x = 1.5 = 0x3FF8000000000000
  EXPECT_EQ(b[27], 0x3F);
  EXPECT_EQ(b[26], 0xF8);
  odometry::Datagram d;
  ASSERT_EQ(odometry::decode(b, d), odometry::DecodeResult::Ok);
  EXPECT_EQ(d.seq, 0x01020304u);
  EXPECT_EQ(d.time_ns, -2);
  EXPECT_EQ(d.pose.x, 1.5);
  EXPECT_EQ(d.pose.y, -2.0);
  EXPECT_EQ(d.pose.z, 0.25);
  EXPECT_EQ(d.pose.yaw, 3.0);
}

TEST(OdometryDatagram, RejectsMalformed) {
  auto b = odometry::encode({1, 0, {1, 2, 3, 4}});
  odometry::Datagram d;
  EXPECT_EQ(odometry::decode(std::span<const uint8_t>(b.data(), 51), d), odometry::DecodeResult::WrongSize);
  auto m = b;
  m[0] = 'X';
  EXPECT_EQ(odometry::decode(m, d), odometry::DecodeResult::BadMagic);
  auto v = b;
  v[4] = 2;
  EXPECT_EQ(odometry::decode(v, d), odometry::DecodeResult::BadVersion);
  auto nan = odometry::encode({1, 0, {std::nan(""), 0, 0, 0}});
  EXPECT_EQ(odometry::decode(nan, d), odometry::DecodeResult::NotFinite);
  EXPECT_TRUE(odometry::seq_newer(0, 0xFFFFFFFFu));
  EXPECT_FALSE(odometry::seq_newer(5, 6));
}

TEST(UdpPoseSource, LoopbackWithStalenessLimit) {
  hal::ManualClock clock(1s);
  UdpPoseSourceConfig cfg;
  cfg.port = 0;
  cfg.staleness = 200ms;
  SetupStatus st;
  auto src = UdpPoseSource::open(cfg, clock, st);
  ASSERT_TRUE(src) << st.message;
  EXPECT_FALSE(src->latest().has_value());
  EXPECT_NE(src->status().find("no pose yet"), std::string::npos);

  Sender tx(src->port());
  tx.pose(1, 2.0, 3.0, 0.5, 0.1);
  auto p = read_until(*src, [](auto& p) { return p.has_value(); });
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->stamp, hal::Time(1s));  // receiver's clock
  EXPECT_EQ(p->pose.x, 2.0);
  EXPECT_EQ(p->pose.yaw, 0.1);

  clock.advance(150ms);
  EXPECT_TRUE(src->latest().has_value());  // 150 ms old: fresh
  clock.advance(100ms);
  EXPECT_FALSE(src->latest().has_value());  // 250 ms old: stale
  EXPECT_EQ(src->stats().stale_reads, 1u);
  EXPECT_NE(src->status().find("STALE"), std::string::npos);

  tx.pose(2, 4.0);
  p = read_until(*src, [](auto& p) { return p && p->pose.x == 4.0; });
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->stamp, hal::Time(1250ms));

  // An older datagram (seq 1) is dropped; junk is counted.
  tx.pose(1, -1.0);
  const uint8_t junk[3] = {1, 2, 3};
  tx.send(junk);
  tx.pose(3, 5.0);
  p = read_until(*src, [](auto& p) { return p && p->pose.x == 5.0; });
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(src->stats().out_of_order, 1u);
  EXPECT_EQ(src->stats().malformed, 1u);
  EXPECT_EQ(src->stats().last_error, odometry::DecodeResult::WrongSize);

  // A restarted sender (seq back to 0 after a long run) is accepted.
  tx.pose(5000, 6.0);
  p = read_until(*src, [](auto& p) { return p && p->pose.x == 6.0; });
  ASSERT_TRUE(p.has_value());
  tx.pose(0, 7.0);
  p = read_until(*src, [](auto& p) { return p && p->pose.x == 7.0; });
  ASSERT_TRUE(p.has_value());
}
