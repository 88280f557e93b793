// LiDAR dropout against a real agent (issue 9, docs/faults.md): drone 0 of the
// small security building loses its LiDAR for 5 s while it flies. Its
// teammates are silenced on the team bus first, so its map grows only from
// its own sweeps. Expected: nothing enters the map while no fresh sweep
// arrives (a silent LiDAR, or one that delivers empty, repeated or late
// sweeps); the drone slows and holds once the last fresh sweep is older than
// the watchdog allows; it resumes when sweeps come back; no collision.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/integration/security/security_world.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;

namespace {

constexpr int kDrone = 0;
constexpr double kDropoutS = 5.0;
constexpr double kHeldAfterS = 2.5;   // from the start of the dropout: held by then (stop_after 1.2 s + braking)
constexpr double kHeldSpeed = 0.05;   // m/s
constexpr double kResumeWithinS = 4.0;
constexpr double kGoalAheadM = 4.0;   // the dropout strikes with the goal this far ahead

// A LiDAR that fails in [from, to): silent, or (junk) delivering sweeps that
// must not be fused: the last good one again, an empty one, one 2 s old.
class FaultyLidar final : public hal::Lidar {
 public:
  FaultyLidar(hal::Lidar& inner, const hal::Clock& clock) : inner_(inner), clock_(clock) {}
  void fail(double from, double to, bool junk) {
    from_ = from;
    to_ = to;
    junk_ = junk;
  }
  std::optional<hal::LidarScan> poll() override {
    auto s = inner_.poll();
    const double t = hal::to_seconds(clock_.now());
    if (t < from_ || t >= to_) {
      if (s) last_ = *s;
      return s;
    }
    if (!s || !junk_) return std::nullopt;
    ++junk_sent_;
    switch (junk_sent_ % 3) {
      case 0: return last_;  // repeated
      case 1: return hal::LidarScan{s->stamp, {}, {}};  // empty
      default: {
        hal::LidarScan late = *s;  // late: stamped 2 s ago
        late.stamp = s->stamp - hal::from_seconds(2.0);
        return late;
      }
    }
  }
  double max_range() const override { return inner_.max_range(); }
  double mount_height() const override { return inner_.mount_height(); }
  int junk_sent() const { return junk_sent_; }

 private:
  hal::Lidar& inner_;
  const hal::Clock& clock_;
  double from_ = 1e18, to_ = 1e18;
  bool junk_ = false;
  hal::LidarScan last_;
  int junk_sent_ = 0;
};

struct Counts {
  size_t known = 0;
  bool operator==(const Counts& o) const { return known == o.known; }
};
Counts count(const GridMap& g) {
  Counts c;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) c.known += g.at({x, y}) != Cell::Unknown;
  return c;
}

void run_dropout(bool junk) {
  std::unique_ptr<FaultyLidar> lidar;
  SecurityWorldOptions o;
  o.before_agent = [&](sim::World& world, Robot& r) {
    if (r.id != kDrone) return;
    lidar = std::make_unique<FaultyLidar>(*r.sim->hal().lidar, world.clock());
    r.sim->hal().lidar = lidar.get();
  };
  SecurityWorld w(o);
  w.start_mission();
  w.run_for(8.0);
  w.bus().set_down(1, true);
  w.bus().set_down(2, true);
  Robot& d = w.robot(kDrone);
  auto pose = [&] { return d.sim->body().pose(); };
  // Wait until the drone flies with its goal still far (the dropout strikes mid-route).
  hal::Pose last = pose();
  double speed = 0;
  auto tick = [&] {
    w.tick();
    const auto p = pose();
    speed = std::hypot(p.x - last.x, p.y - last.y) / 0.1;
    last = p;
  };
  auto goal_far = [&] {
    const auto st = d.agent->status();
    return st.target && std::hypot(st.target->x - pose().x, st.target->y - pose().y) > kGoalAheadM;
  };
  w.run_for(1.0);  // teammates' last map deltas are in
  for (double until = w.time_s() + 60; w.time_s() < until && !(speed >= 0.3 && goal_far());) tick();
  ASSERT_GE(speed, 0.3) << "drone 0 never flew";
  ASSERT_TRUE(goal_far()) << "drone 0 never had a far goal";
  const hal::Vec2 goal = *d.agent->status().target;

  const int collisions = w.world().stats().collisions;
  const auto accepted0 = d.agent->scan_watchdog().stats().accepted;
  const double t0 = w.time_s();
  lidar->fail(t0, t0 + kDropoutS, junk);
  tick();
  const Counts before = count(d.agent->map());
  double worst_held_speed = 0;
  while (w.time_s() < t0 + kDropoutS - 0.05) {
    tick();

    if (w.time_s() >= t0 + kHeldAfterS) worst_held_speed = std::max(worst_held_speed, speed);
  }
  const Counts during = count(d.agent->map());
  EXPECT_EQ(during.known, before.known) << "cells entered the map while the LiDAR gave nothing fresh";
  EXPECT_EQ(d.agent->scan_watchdog().stats().accepted, accepted0) << d.agent->scan_watchdog().status();
  EXPECT_LE(worst_held_speed, kHeldSpeed) << "the drone kept moving without fresh sweeps";
  EXPECT_GE(d.agent->scan_watchdog().stats().holds, 1u);
  ASSERT_TRUE(d.agent->status().target) << "the drone gave up its goal while held";
  EXPECT_LT(std::hypot(d.agent->status().target->x - goal.x, d.agent->status().target->y - goal.y), 1e-6)
      << "the drone changed its goal while held";
  if (junk) {
    EXPECT_GT(lidar->junk_sent(), 5);
    const auto& s = d.agent->scan_watchdog().stats();
    EXPECT_GT(s.repeated, 0u);
    EXPECT_GT(s.empty, 0u);
    EXPECT_GT(s.stale, 0u);
  }
  std::printf("dropout (%s): held speed <= %.3f m/s, %s\n", junk ? "junk sweeps" : "silent", worst_held_speed,
              d.agent->scan_watchdog().status().c_str());

  // Sweeps are back: the map grows and the drone moves again.
  const hal::Pose at_end = pose();
  double moved = 0;
  for (double until = w.time_s() + kResumeWithinS; w.time_s() < until && moved < 0.3;) {
    tick();
    moved = std::hypot(pose().x - at_end.x, pose().y - at_end.y);
  }
  EXPECT_GE(moved, 0.3) << "the drone did not resume within " << kResumeWithinS << " s";
  EXPECT_GT(d.agent->scan_watchdog().stats().accepted, accepted0);
  EXPECT_EQ(w.world().stats().collisions, collisions);
}

}  // namespace

TEST(LidarDropout, SilentLidarHoldsTheRobotAndNothingEntersTheMap) { run_dropout(false); }

TEST(LidarDropout, EmptyRepeatedAndLateSweepsAreNotFused) { run_dropout(true); }
