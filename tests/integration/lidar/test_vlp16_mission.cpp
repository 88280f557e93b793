// The simulated LiDAR through the real VLP-16 path (issue 8): sweeps encoded
// as 1206-byte packets, sent over UDP on loopback to a Vlp16Lidar driver.
//  - the conversion: every point comes back on its ring, within half a
//    firing step of azimuth and 1 mm of range (2 mm quantization);
//  - the home mission with --lidar vlp16 succeeds, and its report shows the
//    packets really went through the socket.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/manual_clock.hpp"
#include "tools/runner/mission_runner.hpp"
#include "tools/runner/vlp16_loopback_lidar.hpp"

using namespace dvlc;
using namespace dvlc::tools;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

// A LiDAR like the simulator's: `columns` azimuths counter-clockwise from +x,
// 16 rings at -15 + 2k deg, one sweep per poll() call.
class FakeSweepLidar final : public hal::Lidar {
 public:
  FakeSweepLidar(const hal::Clock& clock, int columns) : clock_(clock), columns_(columns) {}
  std::optional<hal::LidarScan> poll() override {
    hal::LidarScan s;
    s.stamp = clock_.now();
    for (int c = 0; c < columns_; ++c) {
      const double az = 2 * M_PI * c / columns_;
      for (int k = 0; k < 16; ++k) {
        if ((c + k) % 11 == 0) continue;  // some rays without a return
        const double el = (-15.0 + 2 * k) * M_PI / 180.0;
        const double r = 1.0 + 0.0137 * c + 0.211 * k;  // not on the 2 mm grid
        const double h = r * std::cos(el);
        s.points.push_back({float(h * std::cos(az)), float(h * std::sin(az)), float(r * std::sin(el))});
        s.ring.push_back(static_cast<uint8_t>(k));
      }
    }
    last_ = s;
    return s;
  }
  double max_range() const override { return 20.0; }
  double mount_height() const override { return 0.5; }
  hal::LidarScan last_;

 private:
  const hal::Clock& clock_;
  int columns_;
};

double azimuth_deg(const hal::Point3f& p) {
  double a = std::atan2(double(p.y), double(p.x)) * 180.0 / M_PI;
  return a < 0 ? a + 360.0 : a;
}

std::string brief(const Report& r) {
  json b = r;
  b.erase("timeline");
  return b.dump(1);
}

}  // namespace

TEST(Vlp16Loopback, FiringGridOfTheVlp16) {
  // 10 Hz: 1808 firings (0.2 deg, 75.3 packets): 75 whole packets.
  EXPECT_EQ(Vlp16LoopbackLidar::firings_per_turn(10.0), 75 * 24);
  // 4 Hz: 4521 firings in 0.25 s -> 188 packets of 24 firings.
  EXPECT_EQ(Vlp16LoopbackLidar::firings_per_turn(4.0), 188 * 24);
}

TEST(Vlp16Loopback, SweepComesBackThroughTheSocket) {
  hal::ManualClock clock(hal::from_seconds(12.5));
  FakeSweepLidar sim(clock, 900);  // the mission's 0.4 deg step
  Vlp16LoopbackConfig cfg;
  cfg.sweep_rate_hz = 4.0;
  cfg.min_range = 0.1;
  cfg.max_range = 100.0;
  std::string err;
  auto lidar = Vlp16LoopbackLidar::open(sim, clock, cfg, &err);
  ASSERT_TRUE(lidar) << err;
  EXPECT_DOUBLE_EQ(lidar->mount_height(), 0.5);
  EXPECT_DOUBLE_EQ(lidar->max_range(), 20.0);

  for (int sweep = 0; sweep < 3; ++sweep) {
    clock.advance(250ms);
    auto out = lidar->poll();
    ASSERT_TRUE(out) << "sweep " << sweep << " not handed out in the same poll";
    const hal::LidarScan& in = sim.last_;
    EXPECT_EQ(out->stamp, clock.now());  // stamped on receipt, on the injected clock
    ASSERT_EQ(out->points.size(), in.points.size());
    ASSERT_EQ(out->ring.size(), out->points.size());
    // Match each input point to an output point on the same ring at the
    // nearest azimuth: within half a firing step (360 / 4512 / 2 deg) and 1 mm.
    const double half_step = 360.0 / Vlp16LoopbackLidar::firings_per_turn(4.0) / 2 + 0.006;  // + 0.01 deg rounding
    std::vector<std::vector<size_t>> by_ring(16);
    for (size_t j = 0; j < out->points.size(); ++j) by_ring[out->ring[j]].push_back(j);
    double worst_az = 0, worst_r = 0;
    for (size_t i = 0; i < in.points.size(); ++i) {
      const auto& p = in.points[i];
      const double az = azimuth_deg(p), r = std::hypot(p.x, p.y, p.z);
      double best = 1e9;
      size_t bj = 0;
      for (size_t j : by_ring[in.ring[i]]) {
        double d = std::fabs(azimuth_deg(out->points[j]) - az);
        d = std::min(d, 360.0 - d);
        if (d < best) best = d, bj = j;
      }
      const auto& q = out->points[bj];
      worst_az = std::max(worst_az, best);
      worst_r = std::max(worst_r, std::fabs(std::hypot(q.x, q.y, q.z) - r));
      // The elevation is the laser's, exactly the ring's.
      const double el = std::atan2(double(q.z), std::hypot(double(q.x), double(q.y))) * 180.0 / M_PI;
      ASSERT_NEAR(el, -15.0 + 2 * in.ring[i], 1e-3);
    }
    EXPECT_LE(worst_az, half_step);
    EXPECT_LE(worst_r, 0.001 + 1e-5);
    EXPECT_GT(worst_r, 0.0);  // quantized: not the simulator's floats passed through
  }
  const auto& s = lidar->stats();
  EXPECT_EQ(s.sweeps_in, 3u);
  EXPECT_EQ(s.sweeps_out, 3u);
  EXPECT_EQ(s.packets_sent, 3u * 188);
  EXPECT_EQ(s.packets_received, s.packets_sent);
  EXPECT_EQ(s.sweeps_incomplete, 0u);
  EXPECT_EQ(lidar->driver().assembler_stats().scans, 3u);
  const json rep = lidar->report();
  EXPECT_EQ(rep["packets_per_sweep"], 188);
  EXPECT_EQ(rep["bad_packets"], 0);
}

TEST(Vlp16Mission, HomeSucceedsOverTheVlp16Path) {
  RunOptions o;
  o.scenario = "home";
  o.seed = 1;
  o.pictures = false;
  o.progress = false;
  o.lidar = "vlp16";
  // The manipulator's base and arm over CAN (the default), as in every mission.
  o.budget_s = 400.0;  // success at ~111 s of sim time; bounds a failing run
  const Report r = run_mission(o);
  ASSERT_TRUE(r.contains("lidar_vlp16")) << brief(r);
  const json& l = r["lidar_vlp16"];
  ASSERT_EQ(l.size(), r["steps"].size()) << "every robot's LiDAR goes through the VLP-16 path";
  for (const auto& [id, c] : l.items()) {
    EXPECT_GT(c["sweeps_in"].get<uint64_t>(), 100u) << id;
    EXPECT_EQ(c["packets_sent"].get<uint64_t>(), c["sweeps_in"].get<uint64_t>() * c["packets_per_sweep"].get<uint64_t>())
        << id;
    EXPECT_EQ(c["packets_received"], c["packets_sent"]) << id;
    EXPECT_EQ(c["sweeps_out"], c["sweeps_in"]) << id;
    EXPECT_EQ(c["sweeps_incomplete"], 0) << id;
    EXPECT_EQ(c["bad_packets"], 0) << id;
    EXPECT_GT(c["points_out"].get<uint64_t>(), 1000u * c["sweeps_out"].get<uint64_t>()) << id;
  }
  EXPECT_EQ(r["actuators"], "can") << brief(r);
  EXPECT_TRUE(r["success"].get<bool>()) << brief(r);
}
