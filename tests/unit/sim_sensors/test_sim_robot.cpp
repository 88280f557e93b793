#include <gtest/gtest.h>

#include <cmath>

#include "sim_hal/sim_robot.hpp"
#include "tests/unit/sim_sensors/test_worlds.hpp"

using namespace dvlc;
using namespace dvlc::sim;
using namespace std::chrono_literals;

namespace {
// Position-only damped least squares on the world-frame end effector.
bool reach(DiffDriveBody& body, const Vec3& goal, hal::JointVector& q) {
  const ArmBody& arm = *body.arm();
  auto ee = [&](const hal::JointVector& j) {
    return ArmBody::body_to_world(body.pose(), arm.model().forward_kinematics(j));
  };
  for (int it = 0; it < 400; ++it) {
    const hal::Transform t = ee(q);
    const double e[3] = {goal.x - t.x(), goal.y - t.y(), goal.z - t.z()};
    if (std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) < 0.005) return true;
    double J[3][6];
    for (int j = 0; j < 6; ++j) {
      hal::JointVector dq = q;
      dq[j] += 1e-6;
      const hal::Transform t2 = ee(dq);
      J[0][j] = (t2.x() - t.x()) / 1e-6;
      J[1][j] = (t2.y() - t.y()) / 1e-6;
      J[2][j] = (t2.z() - t.z()) / 1e-6;
    }
    // dq = J^T (J J^T + l^2 I)^-1 e, solved by Cramer's rule.
    double A[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        A[r][c] = r == c ? 0.01 : 0.0;
        for (int k = 0; k < 6; ++k) A[r][c] += J[r][k] * J[c][k];
      }
    auto det3 = [](double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double D = det3(A);
    double y[3];
    for (int c = 0; c < 3; ++c) {
      double M[3][3];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) M[r][k] = k == c ? e[r] : A[r][k];
      y[c] = det3(M) / D;
    }
    for (int j = 0; j < 6; ++j) {
      double s = 0;
      for (int r = 0; r < 3; ++r) s += J[r][j] * y[r];
      q[j] = std::clamp(q[j] + std::clamp(s, -0.2, 0.2), arm.model().joints[j].lower, arm.model().joints[j].upper);
    }
  }
  return false;
}
}  // namespace

TEST(SimRobot, DroneHalIsWiredAndFlies) {
  World w(test::two_rooms(DoorState::Open));
  auto r = SimRobot::create(w, SimRobotConfig::for_type(0, BodyType::Drone));
  hal::RobotHal& h = r->hal();
  ASSERT_NE(h.flight, nullptr);
  EXPECT_EQ(h.base, nullptr);
  EXPECT_EQ(h.arm, nullptr);
  EXPECT_EQ(h.clock, &w.clock());
  ASSERT_EQ(h.cameras.size(), 4u);
  EXPECT_EQ(h.cameras[1]->info().name, "left");
  const auto p0 = h.pose->latest();
  ASSERT_TRUE(p0);
  EXPECT_DOUBLE_EQ(p0->pose.x, 2.0);  // the scenario start of robot 0
  EXPECT_DOUBLE_EQ(p0->pose.z, 1.5);
  h.flight->command(1.0, 0, 0, 0);
  w.run_for(3s);
  EXPECT_GT(h.pose->latest()->pose.x, 4.0);
  EXPECT_EQ(h.flight->state(), hal::ActuatorState::Moving);
}

TEST(SimRobot, SensorsSampleAtTheirRatesOnSimTime) {
  World w(test::two_rooms(DoorState::Closed));
  auto r = SimRobot::create(w, SimRobotConfig::for_type(1, BodyType::MobileManipulator));
  hal::RobotHal& h = r->hal();
  ASSERT_TRUE(h.lidar->poll());   // t = 0: first sweep
  EXPECT_FALSE(h.lidar->poll());  // nothing new yet
  w.run_for(60ms);
  EXPECT_FALSE(h.lidar->poll());
  w.run_for(60ms);
  const auto s = h.lidar->poll();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->stamp, w.now());
  EXPECT_DOUBLE_EQ(h.lidar->mount_height(), 0.5);
  const auto img = h.cameras[0]->latest();
  ASSERT_TRUE(img && !img->empty());
  w.run_for(100ms);
  EXPECT_EQ(r->camera(0).latest()->stamp, img->stamp);  // 2 Hz: same frame
  w.run_for(500ms);
  EXPECT_GT(r->camera(0).latest()->stamp, img->stamp);
  EXPECT_EQ(r->camera(0).frames(), 2u);
}

TEST(SimRobot, DeterministicForASeed) {
  auto scan_of = [](uint64_t seed) {
    WorldOptions o;
    o.seed = seed;
    World w(test::two_rooms(DoorState::Closed), o);
    SimRobotConfig c = SimRobotConfig::for_type(0, BodyType::Drone);
    c.lidar.dropout_rate = 0.02;
    c.pose_noise.sigma_xy = 0.05;
    auto r = SimRobot::create(w, c);
    auto s = r->hal().lidar->poll();
    return std::make_pair(s->points, r->hal().pose->latest()->pose.x);
  };
  const auto a = scan_of(3), b = scan_of(3), c = scan_of(4);
  ASSERT_EQ(a.first.size(), b.first.size());
  for (size_t i = 0; i < a.first.size(); ++i) ASSERT_EQ(a.first[i].x, b.first[i].x);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.second, c.second);
}

// The manipulator drives up to the door, reaches the handle with its arm and
// pulls it back: the door opens, and the robot can then drive through.
TEST(SimRobot, ManipulatorOpensTheDoorWithItsArm) {
  World w(test::two_rooms(DoorState::Closed));
  SimRobotConfig c = SimRobotConfig::for_type(1, BodyType::MobileManipulator);
  auto r = SimRobot::create(w, c, {4.45, 3.0, 0, 0});  // facing the doorway (+x), 0.55 m from it
  hal::RobotHal& h = r->hal();
  DiffDriveBody& body = *r->ground();
  const DoorModel& door = *w.find_door("mid_door");
  const Vec3 handle = door.handle_point(1);
  hal::JointVector q = h.arm->joints();
  ASSERT_TRUE(reach(body, handle, q));
  ASSERT_TRUE(h.arm->command_joints(q));
  w.run_for(6s);
  EXPECT_TRUE(door.engaged(1));
  EXPECT_EQ(door.phase(), DoorPhase::Closed);
  // A straight pull away from the door plane, in small Cartesian steps (a
  // joint-space jump could swing the hand off the handle and release it).
  for (double back = 0.02; back <= 0.26; back += 0.02) {
    ASSERT_TRUE(reach(body, {handle.x - back, handle.y, handle.z}, q));
    ASSERT_TRUE(h.arm->command_joints(q));
    for (int k = 0; k < 20; ++k) {
      w.step();
      const auto e = body.end_effector();
      if (std::getenv("DVLC_DEBUG_ARM"))
        std::printf("t=%.2f ee %.3f %.3f %.3f engaged %d\n", w.time_s(), e->x, e->y, e->z, door.engaged(1));
    }
  }
  w.run_for(2s);
  EXPECT_EQ(door.phase(), DoorPhase::Open);
  bool logged = false;
  for (const auto& e : w.events())
    if (e.kind == WorldEvent::Kind::DoorOpened && e.door == "mid_door" && e.robot == 1) logged = true;
  EXPECT_TRUE(logged);
  h.base->command(0.5, 0);
  w.run_for(6s);
  EXPECT_GT(h.pose->latest()->pose.x, 6.0);
}
