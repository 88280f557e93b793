// FleetClockFollower (tools/dvlc, the operator's view of the fleet clock) over
// a real MemoryTeamBus: it follows the newest timestamp of the messages its
// key opens, ignores unsigned and wrongly keyed ones, reads the fallback until
// then, and an operator sealing at the followed time gets its message accepted
// by a robot whose fleet clock is far from the operator's own.
#include <gtest/gtest.h>

#include "hal/manual_clock.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "tools/dvlc/fleet_clock_follower.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {

const std::vector<uint8_t> kKey(32, 0x3c);
const std::vector<uint8_t> kOther(32, 0xc3);
constexpr int kOperator = 99;

struct Fixture {
  hal::ManualClock bus_clock;   // delivery only
  hal::ManualClock sim;         // the robots' fleet clock (sim time)
  hal::ManualClock operator_wall{hal::Time(1'700'000'000'000'000'000)};  // the operator's system clock
  MemoryTeamBus bus{bus_clock, 0ms, 0.0, 1};
  MemoryTeamLink robot_raw{bus, 0}, forger_raw{bus, 1}, operator_raw{bus, kOperator};
  AuthenticatedTeamLink robot{robot_raw, kKey, sim, {30s, {0, 1, kOperator}}};
  AuthenticatedTeamLink forger{forger_raw, kOther, sim, {30s, {0, 1, kOperator}}};
  tools::FleetClockFollower follower{operator_raw, kKey, operator_wall};
  Fixture() {
    for (int id : {0, 1, kOperator}) bus.attach(id);
  }
  void drain() {
    while (follower.receive()) {
    }
  }
};

TEST(FleetClockFollower, FollowsVerifiedTimestampsOnly) {
  Fixture f;
  EXPECT_FALSE(f.follower.synced());
  EXPECT_EQ(f.follower.clock().now(), f.operator_wall.now()) << "the fallback until a message is verified";
  f.sim.set(hal::Time(0) + 500s);
  f.forger.publish(GoalMsg{true, {1, 1}});               // sealed with another key
  f.forger_raw.publish(TerminationMsg{"plain"});        // unsigned
  f.drain();
  EXPECT_FALSE(f.follower.synced());
  EXPECT_EQ(f.follower.sealed_seen(), 1u);
  EXPECT_EQ(f.follower.verified(), 0u);
  EXPECT_EQ(f.follower.clock().now(), f.operator_wall.now());

  f.sim.set(hal::Time(0) + 42s);
  f.robot.publish(RobotStateMsg{});
  f.drain();
  ASSERT_TRUE(f.follower.synced());
  EXPECT_EQ(f.follower.verified(), 1u);
  EXPECT_EQ(f.follower.clock().now(), hal::Time(0) + 42s);
  // Newest wins; an older one (transient-local history) does not move it back.
  f.sim.set(hal::Time(0) + 45s);
  f.robot.publish(GoalMsg{true, {2, 2}});
  f.drain();
  EXPECT_EQ(f.follower.clock().now(), hal::Time(0) + 45s);
  f.sim.set(hal::Time(0) + 43s);
  f.robot.publish(DiscoveryMsg{"a sofa", "sofa", false, {1, 1}});
  f.drain();
  EXPECT_EQ(f.follower.clock().now(), hal::Time(0) + 45s);
  // A forged message stamped in the future does not move it either.
  f.sim.set(hal::Time(0) + 900s);
  f.forger.publish(GoalMsg{true, {3, 3}});
  f.drain();
  EXPECT_EQ(f.follower.clock().now(), hal::Time(0) + 45s);
}

TEST(FleetClockFollower, OperatorSealedAtTheFollowedTimeIsAcceptedByTheRobot) {
  Fixture f;
  AuthenticatedTeamLink op_on_wall(f.follower, kKey, f.operator_wall, {30s, {0, 1}});
  f.sim.set(hal::Time(0) + 120s);
  // Sealed on the operator's own clock: the robot's sim clock is years away.
  op_on_wall.publish(MissionMsg{"find the clock", 0});
  EXPECT_FALSE(f.robot.receive().has_value());
  EXPECT_EQ(f.robot.auth_stats().stale, 1u);

  f.robot.publish(RobotStateMsg{});
  f.drain();
  ASSERT_TRUE(f.follower.synced());
  AuthenticatedTeamLink op(f.follower, kKey, f.follower.clock(), {30s, {0, 1}});
  f.sim.advance(2s);  // the mission arrives a little later in sim time
  op.publish(MissionMsg{"find the clock", 0});
  auto e = f.robot.receive();
  ASSERT_TRUE(e.has_value()) << f.robot.status();
  EXPECT_EQ(e->sender, kOperator);
  ASSERT_TRUE(std::holds_alternative<MissionMsg>(e->body));
  EXPECT_EQ(std::get<MissionMsg>(e->body).instruction, "find the clock");
}

}  // namespace
