#include <gtest/gtest.h>

#include <cmath>

#include "sim_hal/kinematics/arm_body.hpp"
#include "sim_hal/kinematics/diff_drive_body.hpp"
#include "sim_hal/kinematics/drone_body.hpp"
#include "sim_hal/world/world.hpp"
#include "tests/unit/sim_sensors/test_worlds.hpp"

using namespace dvlc;
using namespace dvlc::sim;
using namespace std::chrono_literals;

namespace {

// A body whose end effector is placed by the test.
class ScriptedArm final : public Body {
 public:
  explicit ScriptedArm(int id) : Body(id) {}
  BodyType type() const override { return BodyType::MobileManipulator; }
  hal::Pose pose() const override { return {}; }
  void set_pose(const hal::Pose&) override {}
  double radius() const override { return 0.35; }
  Vec2 velocity() const override { return {}; }
  void step(double, World&) override {}
  std::optional<Vec3> end_effector() const override { return ee; }
  std::optional<Vec3> ee;
};

// The door of two_rooms runs from (5, 2.5) (hinge) to (5, 3.5) (latch); its axis
// is +y, its left normal -x. The handle on the west face (side +1) is at
// (5 - 0.06, 3.35, 1.0).
struct DoorFixture {
  World world{test::two_rooms(DoorState::Closed)};
  ScriptedArm* arm = nullptr;
  DoorFixture() {
    arm = static_cast<ScriptedArm*>(&world.add_body(std::make_unique<ScriptedArm>(2)));
  }
  void at(double x, double y, double z) {
    arm->ee = Vec3{x, y, z};
    world.step();
  }
  DoorPhase phase() const { return world.find_door("mid_door")->phase(); }
};

}  // namespace

TEST(Bodies, NoTunnellingThroughAWallAtTenMetresPerSecond) {
  WorldOptions o;
  o.dt = 500ms;  // a large step: 5 m per step at 10 m/s
  World w(test::two_rooms(DoorState::Closed), o);
  DroneParams fast;
  fast.max_speed = 10;
  fast.max_accel = 1000;
  auto& d = static_cast<DroneBody&>(w.add_body(std::make_unique<DroneBody>(0, hal::Pose{2, 1, 1.5, 0}, fast)));
  auto& leaf = static_cast<DroneBody&>(w.add_body(std::make_unique<DroneBody>(1, hal::Pose{2, 3, 1.5, 0}, fast)));
  d.command(10, 0, 0, 0);
  leaf.command(10, 0, 0, 0);
  for (int i = 0; i < 4; ++i) w.step();
  EXPECT_LT(d.pose().x, 5 - kWallThickness / 2 - 0.3 + 1e-3);
  EXPECT_GT(d.pose().x, 5 - kWallThickness / 2 - 0.3 - 0.01);
  EXPECT_LT(leaf.pose().x, 5 - 0.02 - 0.3 + 1e-3);  // the 4 cm door leaf holds too
  EXPECT_GT(leaf.pose().x, 5 - 0.02 - 0.3 - 0.01);
  EXPECT_EQ(d.velocity().x, 0.0);
  int collisions = 0;
  for (const auto& e : w.events())
    if (e.kind == WorldEvent::Kind::Collision) ++collisions;
  EXPECT_EQ(collisions, 2);  // one event per contact, not per step
  EXPECT_NE(w.events()[0].describe().find("collided with"), std::string::npos);
}

TEST(Bodies, ClosedDoorBlocksAGroundRobotOpenDoorLetsItThrough) {
  for (DoorState s : {DoorState::Closed, DoorState::Open}) {
    World w(test::two_rooms(s));
    auto& b = static_cast<DiffDriveBody&>(w.add_body(std::make_unique<DiffDriveBody>(1, hal::Pose{3, 3, 0, 0})));
    b.command(0.8, 0);
    w.run_for(8s);
    if (s == DoorState::Closed) {
      EXPECT_NEAR(b.pose().x, 5 - 0.02 - 0.35, 0.01);
      ASSERT_FALSE(w.events().empty());
      EXPECT_EQ(w.events()[0].what, "door mid_door");
    } else {
      EXPECT_GT(b.pose().x, 7.0);
      EXPECT_TRUE(w.events().empty() || w.events()[0].kind != WorldEvent::Kind::Collision ||
                  w.events()[0].where.x > 8.0);
    }
  }
}

TEST(Bodies, DroneFliesOverALowObjectButNotATallOne) {
  Scenario s = test::box_room();
  s.objects.push_back(test::make_object("low", "table", {4, 2}, {1, 1}, 0.75));
  s.objects.push_back(test::make_object("tall", "bookshelf", {4, 4}, {1, 1}, 1.9));
  World w(s);
  auto& a = static_cast<DroneBody&>(w.add_body(std::make_unique<DroneBody>(0, hal::Pose{2, 2, 1.5, 0})));
  auto& b = static_cast<DroneBody&>(w.add_body(std::make_unique<DroneBody>(1, hal::Pose{2, 4, 1.5, 0})));
  a.command(1, 0, 0, 0);
  b.command(1, 0, 0, 0);
  w.run_for(5s);
  EXPECT_GT(a.pose().x, 5.5);
  EXPECT_NEAR(b.pose().x, 3.5 - 0.3, 0.01);
  // A ground robot is stopped by the low table too.
  World w2(s);
  auto& g = static_cast<DiffDriveBody&>(w2.add_body(std::make_unique<DiffDriveBody>(2, hal::Pose{2, 2, 0, 0})));
  g.command(0.8, 0);
  w2.run_for(5s);
  EXPECT_NEAR(g.pose().x, 3.5 - 0.35, 0.01);
}

TEST(Bodies, DroneKeepsItsLimits) {
  World w(test::box_room());
  auto& d = static_cast<DroneBody&>(w.add_body(std::make_unique<DroneBody>(0, hal::Pose{2, 3, 0, 0})));
  EXPECT_DOUBLE_EQ(d.pose().z, 1.5);
  d.command(5, 0, 3, 0);
  w.step();
  EXPECT_NEAR(d.velocity().x, 2.0 * 0.02, 1e-9);  // acceleration limited
  w.run_for(3s);
  EXPECT_NEAR(d.velocity().x, 2.0, 1e-9);  // speed limited
  EXPECT_NEAR(d.pose().z, 2.0, 1e-9);      // altitude limited
}

TEST(Arm, ForwardKinematicsInTheWorldFrame) {
  // Base at (2, 3) facing +y; at q = 0 the end effector is at body
  // (0.1 - 0.817, -0.191, 0.444); rotated by 90 degrees: (0.191, -0.717).
  ArmBody arm(hal::ArmModel::default_manipulator());
  const Vec3 p = arm.end_effector_world({2, 3, 0, M_PI / 2});
  EXPECT_NEAR(p.x, 2 + 0.191, 1e-9);
  EXPECT_NEAR(p.y, 3 + 0.1 - 0.817, 1e-9);
  EXPECT_NEAR(p.z, 0.45 + 0.089 - 0.095, 1e-9);
}

TEST(Arm, TracksTargetsWithinVelocityAndJointLimits) {
  ArmBody arm(hal::ArmModel::default_manipulator());
  EXPECT_FALSE(arm.set_targets({0, 4.0, 0, 0, 0, 0}));
  ASSERT_TRUE(arm.set_targets({1.0, -1.0, 0, 0, 0, 0.5}));
  arm.step(0.1);
  EXPECT_NEAR(arm.joints()[0], 0.15, 1e-9);   // 1.5 rad/s
  EXPECT_NEAR(arm.joints()[1], -0.15, 1e-9);
  EXPECT_NEAR(arm.joints()[5], 0.2, 1e-9);    // 2.0 rad/s
  for (int i = 0; i < 20; ++i) arm.step(0.1);
  EXPECT_FALSE(arm.moving());
  EXPECT_NEAR(arm.joints()[0], 1.0, 1e-9);
}

TEST(Doors, OpensWhenTheHandleIsGraspedAndPulled) {
  DoorFixture f;
  f.at(4.5, 3.3, 1.0);  // approaching, not yet at the handle
  f.at(4.90, 3.35, 1.0);  // within 0.15 m of the handle (4.94, 3.35, 1.0)
  EXPECT_TRUE(f.world.find_door("mid_door")->engaged(2));
  EXPECT_EQ(f.phase(), DoorPhase::Closed);
  for (double x = 4.88; x >= 4.68; x -= 0.02) f.at(x, 3.35, 1.0);  // pull 0.22 m
  EXPECT_NE(f.phase(), DoorPhase::Closed);
  ASSERT_FALSE(f.world.events().empty());
  const auto& e = f.world.events().back();
  EXPECT_EQ(e.kind, WorldEvent::Kind::DoorOpened);
  EXPECT_EQ(e.door, "mid_door");
  EXPECT_EQ(e.robot, 2);
  EXPECT_NE(e.describe().find("door mid_door opened by robot 2"), std::string::npos);
  f.world.run_for(1600ms);
  EXPECT_EQ(f.phase(), DoorPhase::Open);
  EXPECT_EQ(f.world.find_door("mid_door")->swing_side(), 1);  // towards the puller (west)
  // The doorway is free for a ground robot now.
  EXPECT_FALSE(f.world.collides({5, 3.1}, 0.35, 0, 1.2));
}

TEST(Doors, HandleReachedWithoutPullingDoesNotOpen) {
  DoorFixture f;
  f.at(4.90, 3.35, 1.0);
  for (int i = 0; i < 100; ++i) f.at(4.90 + 0.01 * std::sin(i * 0.3), 3.35, 1.0);  // dithering at the handle
  f.world.run_for(2s);
  EXPECT_EQ(f.phase(), DoorPhase::Closed);
  EXPECT_TRUE(f.world.collides({5, 3.0}, 0.35, 0, 1.2));
}

TEST(Doors, PullingAwayFromTheHandleDoesNotOpen) {
  DoorFixture f;
  f.at(4.90, 3.35, 1.0);  // grasp
  for (double y = 3.35; y >= 2.95; y -= 0.05) f.at(4.90, y, 1.0);  // slide along the door
  for (double x = 4.88; x >= 4.50; x -= 0.02) f.at(x, 2.95, 1.0);  // then pull
  EXPECT_EQ(f.phase(), DoorPhase::Closed);
  // Pulling without ever touching the handle does nothing either.
  DoorFixture g;
  for (double x = 4.90; x >= 4.50; x -= 0.02) g.at(x, 3.0, 1.6);
  EXPECT_EQ(g.phase(), DoorPhase::Closed);
}

TEST(Doors, OpensFromTheOtherSideTowardsThatSide) {
  DoorFixture f;
  f.at(5.10, 3.35, 1.0);
  for (double x = 5.12; x <= 5.34; x += 0.02) f.at(x, 3.35, 1.0);
  EXPECT_NE(f.phase(), DoorPhase::Closed);
  EXPECT_EQ(f.world.find_door("mid_door")->swing_side(), -1);
}
