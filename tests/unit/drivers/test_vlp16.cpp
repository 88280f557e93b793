// VLP-16 packet codec, sweep assembler, encoder and the UDP path on loopback.
// Expected points are computed by hand from the manual's formulas:
//   x = r cos(w) cos(a), y = -r cos(w) sin(a), z = r sin(w)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "drivers/lidar/vlp16_codec.hpp"
#include "drivers/lidar/vlp16_lidar.hpp"
#include "drivers/lidar/vlp16_packet_sender.hpp"
#include "drivers/lidar/vlp16_scan_assembler.hpp"
#include "drivers/lidar/vlp16_scan_encoder.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {

// The bytes of a packet written by hand at the manual's offsets.
struct RawPacket {
  std::vector<uint8_t> b = std::vector<uint8_t>(1206, 0);
  void put16(size_t off, uint16_t v) {
    b[off] = v & 0xFF;
    b[off + 1] = v >> 8;
  }
  void block(int k, uint16_t azimuth) {
    b[k * 100] = 0xFF;  // flag, wire order FF EE
    b[k * 100 + 1] = 0xEE;
    put16(k * 100 + 2, azimuth);
  }
  void ret(int k, int r, uint16_t dist, uint8_t refl) {
    put16(k * 100 + 4 + 3 * r, dist);
    b[k * 100 + 4 + 3 * r + 2] = refl;
  }
};

// Blocks at 90.00, 90.40, ... 94.40 deg; four returns set.
RawPacket hand_packet() {
  RawPacket p;
  for (int k = 0; k < 12; ++k) p.block(k, static_cast<uint16_t>(9000 + 40 * k));
  p.ret(0, 0, 5000, 10);   // block 0, laser 0 (-15 deg), 10 m, at 90.00 deg
  p.ret(0, 1, 2500, 20);   // block 0, laser 1 (+1 deg), 5 m
  p.ret(0, 31, 1000, 30);  // block 0, second sequence, laser 15 (+15 deg), 2 m, at 90.20 deg
  p.ret(11, 23, 4000, 40); // block 11, second sequence, laser 7 (+7 deg), 8 m, at 94.60 deg (previous gap)
  // timestamp 0x12345678 us, strongest return, VLP-16
  p.b[1200] = 0x78, p.b[1201] = 0x56, p.b[1202] = 0x34, p.b[1203] = 0x12;
  p.b[1204] = 0x37, p.b[1205] = 0x22;
  return p;
}

void expect_point(const vlp16::Point& p, double x, double y, double z) {
  EXPECT_NEAR(p.x, x, 2e-5);
  EXPECT_NEAR(p.y, y, 2e-5);
  EXPECT_NEAR(p.z, z, 2e-5);
}

// A sweep like the simulated LiDAR's: 1800 columns counter-clockwise from +x,
// 16 rings at -15 + 2k deg, ranges varying with column and ring.
hal::LidarScan sim_like_scan(hal::Time stamp, int stride = 7) {
  hal::LidarScan s;
  s.stamp = stamp;
  for (int c = 0; c < 1800; c += stride) {
    const double az = 2 * M_PI * c / 1800;
    for (int k = 0; k < 16; ++k) {
      const double el = (-15.0 + 2 * k) * M_PI / 180.0;
      const double r = 2.0 + 0.01 * c / 7 + 0.3 * k;
      const double h = r * std::cos(el);
      s.points.push_back({float(h * std::cos(az)), float(h * std::sin(az)), float(r * std::sin(el))});
      s.ring.push_back(static_cast<uint8_t>(k));
    }
  }
  return s;
}

// Every point of `a` has a point of `b` on the same ring within tol (same count).
void expect_same_points(const hal::LidarScan& a, const hal::LidarScan& b, double tol) {
  ASSERT_EQ(a.points.size(), b.points.size());
  std::vector<bool> used(b.points.size(), false);
  for (size_t i = 0; i < a.points.size(); ++i) {
    double best = 1e9;
    size_t bi = 0;
    for (size_t j = 0; j < b.points.size(); ++j) {
      if (used[j] || b.ring[j] != a.ring[i]) continue;
      const double d = std::hypot(a.points[i].x - b.points[j].x, a.points[i].y - b.points[j].y,
                                  a.points[i].z - b.points[j].z);
      if (d < best) best = d, bi = j;
    }
    ASSERT_LT(best, tol) << "point " << i;
    used[bi] = true;
  }
}

}  // namespace

TEST(Vlp16Codec, LaserRingMapping) {
  for (int l = 0; l < 16; ++l) {
    EXPECT_EQ(vlp16::ring_to_laser(vlp16::laser_to_ring(l)), l);
    EXPECT_EQ(-15 + 2 * vlp16::laser_to_ring(l), vlp16::kLaserElevationDeg[l]);
  }
  EXPECT_EQ(vlp16::laser_to_ring(0), 0);    // -15
  EXPECT_EQ(vlp16::laser_to_ring(1), 8);    // +1
  EXPECT_EQ(vlp16::laser_to_ring(15), 15);  // +15
}

TEST(Vlp16Codec, ParsesHandWrittenPacket) {
  const RawPacket raw = hand_packet();
  vlp16::Packet p;
  ASSERT_EQ(vlp16::decode_packet(raw.b, p), vlp16::DecodeResult::Ok);
  EXPECT_EQ(p.blocks[0].azimuth, 9000);
  EXPECT_EQ(p.blocks[11].azimuth, 9440);
  EXPECT_EQ(p.timestamp_us, 0x12345678u);
  EXPECT_EQ(p.return_mode, 0x37);
  EXPECT_EQ(p.product_id, 0x22);
  EXPECT_EQ(vlp16::firing_azimuth(p, 0, 1), 9020);   // half-way to block 1
  EXPECT_EQ(vlp16::firing_azimuth(p, 11, 1), 9460);  // last block: previous gap

  std::vector<vlp16::Point> pts;
  vlp16::packet_points(p, pts);
  ASSERT_EQ(pts.size(), 4u);
  // 10 m at -15 deg, azimuth 90 deg (pointing right: -y)
  expect_point(pts[0], 0.0, -9.659258, -2.588190);
  EXPECT_EQ(pts[0].ring, 0);
  EXPECT_EQ(pts[0].reflectivity, 10);
  EXPECT_FLOAT_EQ(pts[0].distance, 10.0f);
  // 5 m at +1 deg
  expect_point(pts[1], 0.0, -4.999238, 0.087262);
  EXPECT_EQ(pts[1].ring, 8);
  // 2 m at +15 deg, 90.20 deg
  expect_point(pts[2], -0.006743, -1.931840, 0.517638);
  EXPECT_EQ(pts[2].ring, 15);
  EXPECT_EQ(pts[2].sequence, 1);
  EXPECT_FLOAT_EQ(pts[2].azimuth_deg, 90.2f);
  // 8 m at +7 deg, 94.60 deg
  expect_point(pts[3], -0.636809, -7.914792, 0.974955);
  EXPECT_EQ(pts[3].ring, 11);
  EXPECT_EQ(pts[3].laser, 7);
}

TEST(Vlp16Codec, ForwardAzimuthIsPlusX) {
  RawPacket raw;
  for (int k = 0; k < 12; ++k) raw.block(k, static_cast<uint16_t>(40 * k));
  raw.ret(0, 2, 1500, 1);  // laser 2 (-13 deg), 3 m at azimuth 0
  vlp16::Packet p;
  ASSERT_EQ(vlp16::decode_packet(raw.b, p), vlp16::DecodeResult::Ok);
  std::vector<vlp16::Point> pts;
  vlp16::packet_points(p, pts);
  ASSERT_EQ(pts.size(), 1u);
  expect_point(pts[0], 2.923110, 0.0, -0.674853);
}

TEST(Vlp16Codec, RejectsMalformedPackets) {
  vlp16::Packet p;
  RawPacket raw = hand_packet();
  std::vector<uint8_t> shorter(raw.b.begin(), raw.b.end() - 1);
  EXPECT_EQ(vlp16::decode_packet(shorter, p), vlp16::DecodeResult::WrongSize);
  RawPacket bad_flag = hand_packet();
  bad_flag.b[500] = 0x00;  // block 5's flag
  EXPECT_EQ(vlp16::decode_packet(bad_flag.b, p), vlp16::DecodeResult::BadFlag);
  RawPacket bad_az = hand_packet();
  bad_az.put16(302, 36000);
  EXPECT_EQ(vlp16::decode_packet(bad_az.b, p), vlp16::DecodeResult::BadAzimuth);
}

TEST(Vlp16Codec, EncodeIsByteExactInverse) {
  const RawPacket raw = hand_packet();
  vlp16::Packet p;
  ASSERT_EQ(vlp16::decode_packet(raw.b, p), vlp16::DecodeResult::Ok);
  const auto bytes = vlp16::encode_packet(p);
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), raw.b.begin()));
}

TEST(Vlp16Codec, AzimuthWrapInsideAPacket) {
  RawPacket raw;
  for (int k = 0; k < 12; ++k) raw.block(k, static_cast<uint16_t>((35800 + 40 * k) % 36000));
  vlp16::Packet p;
  ASSERT_EQ(vlp16::decode_packet(raw.b, p), vlp16::DecodeResult::Ok);
  EXPECT_EQ(vlp16::firing_azimuth(p, 4, 1), 35980);
  EXPECT_EQ(vlp16::firing_azimuth(p, 5, 0), 0);
  EXPECT_EQ(vlp16::firing_azimuth(p, 5, 1), 20);
}

TEST(Vlp16Assembler, SplitsSweepsAtTheCutAngle) {
  Vlp16ScanEncoder enc;
  EXPECT_EQ(enc.packets_per_scan(), 75);
  std::vector<Vlp16PacketBytes> a, b;
  const auto s1 = sim_like_scan(1s);
  enc.encode(s1, a);
  enc.encode(sim_like_scan(1100ms), b);
  Vlp16ScanAssembler asm_({0.1, 100.0});
  for (size_t i = 0; i < a.size(); ++i) EXPECT_FALSE(asm_.add_packet(a[i], hal::Time(1s) + i * 1ms));
  EXPECT_FALSE(asm_.take().has_value());  // not complete until the turn wraps
  EXPECT_TRUE(asm_.add_packet(b[0], 1100ms));
  auto scan = asm_.take();
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->stamp, hal::Time(1s));
  expect_same_points(s1, *scan, 0.004);
  EXPECT_EQ(asm_.stats().scans, 1u);
  EXPECT_EQ(asm_.stats().bad_packets, 0u);
}

TEST(Vlp16Assembler, CountsBadPacketsAndRangeFilter) {
  Vlp16ScanAssembler asm_({0.5, 9.0});
  std::vector<uint8_t> junk(100, 0);
  EXPECT_FALSE(asm_.add_packet(junk, 0ns));
  EXPECT_EQ(asm_.stats().bad_packets, 1u);
  EXPECT_EQ(asm_.stats().last_error, vlp16::DecodeResult::WrongSize);
  const RawPacket raw = hand_packet();  // 10, 5, 2 and 8 m
  asm_.add_packet(raw.b, 0ns);
  EXPECT_EQ(asm_.stats().out_of_range, 1u);
  EXPECT_TRUE(asm_.flush());
  EXPECT_EQ(asm_.take()->points.size(), 3u);
}

TEST(Vlp16Encoder, RoundTripOfASimulatedSweep) {
  const auto s = sim_like_scan(5s, 3);
  Vlp16ScanEncoder enc;
  std::vector<Vlp16PacketBytes> pk;
  enc.encode(s, pk);
  EXPECT_EQ(enc.stats().points, s.points.size());
  Vlp16ScanAssembler asm_;
  for (const auto& p : pk) asm_.add_packet(p, 5s);
  ASSERT_TRUE(asm_.flush());
  auto back = asm_.take();
  ASSERT_TRUE(back.has_value());
  // 2 mm range quantization; azimuth on the same 0.2 deg grid as the sim.
  expect_same_points(s, *back, 0.004);
  // Timestamps: microseconds past the hour, spread over the 0.1 s turn.
  vlp16::Packet first, last;
  ASSERT_EQ(vlp16::decode_packet(pk.front(), first), vlp16::DecodeResult::Ok);
  ASSERT_EQ(vlp16::decode_packet(pk.back(), last), vlp16::DecodeResult::Ok);
  EXPECT_EQ(first.timestamp_us, 5000000u);
  EXPECT_NEAR(double(last.timestamp_us), 5000000 + 74 * 100000.0 / 75, 1.0);
}

TEST(Vlp16Encoder, BinKeepsTheNearestPoint) {
  hal::LidarScan s;
  s.points = {{5, 0, 0}, {3, 0, 0}};  // both at azimuth 0; ring computed from elevation: 0 deg -> ring 7 or 8
  Vlp16ScanEncoder enc;
  std::vector<Vlp16PacketBytes> pk;
  enc.encode(s, pk);
  EXPECT_EQ(enc.stats().points_merged, 1u);
  Vlp16ScanAssembler asm_;
  for (const auto& p : pk) asm_.add_packet(p, 0ns);
  asm_.flush();
  auto back = asm_.take();
  ASSERT_EQ(back->points.size(), 1u);
  EXPECT_NEAR(std::hypot(back->points[0].x, back->points[0].z), 3.0, 0.003);
}

TEST(Vlp16Lidar, LoopbackUdp) {
  hal::ManualClock clock(10s);
  Vlp16LidarConfig cfg;
  cfg.bind_address = "127.0.0.1";
  cfg.port = 0;  // ephemeral
  cfg.min_range = 0.1;
  SetupStatus st;
  auto lidar = Vlp16Lidar::open(cfg, clock, st);
  ASSERT_TRUE(lidar) << st.message;
  ASSERT_NE(lidar->port(), 0);
  auto sender = Vlp16PacketSender::open("127.0.0.1", lidar->port(), {}, st);
  ASSERT_TRUE(sender) << st.message;

  const auto s1 = sim_like_scan(1s);
  ASSERT_EQ(sender->send_scan(s1), hal::IoResult::Ok);
  ASSERT_EQ(sender->send_scan(sim_like_scan(1100ms)), hal::IoResult::Ok);
  EXPECT_EQ(sender->stats().datagrams, 150u);

  std::optional<hal::LidarScan> got;
  for (int i = 0; i < 200 && !got; ++i) {
    lidar->wait_readable(20ms);
    got = lidar->poll();
  }
  ASSERT_TRUE(got.has_value()) << lidar->status();
  EXPECT_EQ(got->stamp, hal::Time(10s));  // the injected clock at the first packet
  expect_same_points(s1, *got, 0.004);
  EXPECT_GE(lidar->stats().datagrams, 76u);
  EXPECT_EQ(lidar->stats().wrong_size, 0u);
  EXPECT_NE(lidar->status().find("scans=1"), std::string::npos);
}

TEST(Vlp16Lidar, BindErrorsAreActionable) {
  hal::ManualClock clock;
  SetupStatus st;
  Vlp16LidarConfig cfg;
  cfg.bind_address = "not-an-ip";
  EXPECT_FALSE(Vlp16Lidar::open(cfg, clock, st));
  EXPECT_NE(st.message.find("IPv4"), std::string::npos);
  cfg.bind_address = "127.0.0.1";
  cfg.port = 0;
  auto a = Vlp16Lidar::open(cfg, clock, st);
  ASSERT_TRUE(a);
  cfg.port = a->port();
  // SO_REUSEADDR does not let two UDP sockets share a unicast port without SO_REUSEPORT.
  auto b = Vlp16Lidar::open(cfg, clock, st);
  if (!b) {
    EXPECT_NE(st.message.find("cannot bind"), std::string::npos);
  }
}
