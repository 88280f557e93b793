// LiDAR dropout against a real agent (issue 9, docs/faults.md): the
// manipulator of the small security building, driving to a door it was asked
// to open, loses its LiDAR for 5 s. Its teammates are silenced on the team
// bus first, so its map grows only from its own sweeps. Expected: nothing enters the map while no fresh sweep
// arrives (a silent LiDAR, or one that delivers empty, repeated or late
// sweeps); the robot slows and holds once the last fresh sweep is older than
// the watchdog allows; it resumes when sweeps come back; no collision.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tests/integration/security/security_world.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;

namespace {

constexpr int kVictim = 2;  // the manipulator
constexpr double kDropoutS = 5.0;
constexpr double kHeldAfterS = 2.5;   // from the start of the dropout: held by then (stop_after 1.2 s + braking)
constexpr double kHeldSpeed = 0.05;   // m/s
constexpr double kResumeWithinS = 4.0;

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
  std::map<int, std::unique_ptr<FaultyLidar>> lidars;
  SecurityWorldOptions o;
  o.before_agent = [&](sim::World& world, Robot& r) {
    lidars[r.id] = std::make_unique<FaultyLidar>(*r.sim->hal().lidar, world.clock());
    r.sim->hal().lidar = lidars[r.id].get();
  };
  SecurityWorld w(o);
  w.start_mission();
  w.run_for(0.5);
  // Scripted, so that it does not depend on where exploration leads: robot 0
  // asks the manipulator to open the west door; the dropout strikes while it
  // drives there. Its teammates are then silenced.
  w.robot(0).raw_link->publish(AssistRequestMsg{777, "closed door", {5.0, 3.0}, {5.75, 3.0}, "open_door", kVictim});
  std::map<int, hal::Pose> last;
  std::map<int, double> speeds;
  auto pose_of = [&](int id) { return w.robot(id).sim->body().pose(); };
  auto tick = [&] {
    w.tick();
    for (auto& r : w.robots()) {
      const auto p = pose_of(r.id);
      if (last.count(r.id)) speeds[r.id] = std::hypot(p.x - last[r.id].x, p.y - last[r.id].y) / 0.1;
      last[r.id] = p;
    }
  };
  Robot& d = w.robot(kVictim);
  auto driving = [&] {
    const auto p = pose_of(kVictim);
    // (Its mode may read "explore": the plan accepted after the job started sets it.)
    return speeds[kVictim] >= 0.3 && std::hypot(p.x - 5.0, p.y - 3.0) > 2.5;
  };
  for (double until = w.time_s() + 30; w.time_s() < until && !driving();) {
    tick();
  }
  ASSERT_TRUE(driving()) << "the manipulator is not driving to the door";
  for (auto& r : w.robots())
    if (r.id != kVictim) w.bus().set_down(r.id, true);
  FaultyLidar* lidar = lidars[kVictim].get();
  auto pose = [&] { return pose_of(kVictim); };
  double& speed = speeds[kVictim];
  for (int i = 0; i < 2; ++i) tick();  // teammates' last map deltas are in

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
  EXPECT_LE(worst_held_speed, kHeldSpeed) << "the robot kept moving without fresh sweeps";
  EXPECT_GE(d.agent->scan_watchdog().stats().holds, 1u);
  if (junk) {
    EXPECT_GT(lidar->junk_sent(), 5);
    const auto& s = d.agent->scan_watchdog().stats();
    EXPECT_GT(s.repeated, 0u);
    EXPECT_GT(s.empty, 0u);
    EXPECT_GT(s.stale, 0u);
  }
  std::printf("dropout (%s): held speed <= %.3f m/s, %s\n", junk ? "junk sweeps" : "silent", worst_held_speed,
              d.agent->scan_watchdog().status().c_str());

  // Sweeps are back: the map grows and the robot moves again.
  const hal::Pose at_end = pose();
  double moved = 0;
  for (double until = w.time_s() + kResumeWithinS; w.time_s() < until && moved < 0.3;) {
    tick();
    moved = std::hypot(pose().x - at_end.x, pose().y - at_end.y);
  }
  EXPECT_GE(moved, 0.3) << "the robot did not resume within " << kResumeWithinS << " s";
  EXPECT_GT(d.agent->scan_watchdog().stats().accepted, accepted0);
  EXPECT_EQ(w.world().stats().collisions, collisions);
}

}  // namespace

TEST(LidarDropout, SilentLidarHoldsTheRobotAndNothingEntersTheMap) { run_dropout(false); }

TEST(LidarDropout, EmptyRepeatedAndLateSweepsAreNotFused) { run_dropout(true); }
