// Arm planning on the default manipulator: IK to a reachable point and
// refusal of an unreachable one, an OMPL plan around a box, straight-line
// motions, determinism for a seed.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/planning/arm_planner.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

// Arm folded over the front of the base, tool pointing down; end effector
// near (0.59, 0.11, 0.88) in the body frame.
const hal::JointVector kReady{M_PI, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};

struct Box {
  double x0, x1, y0, y1, z0, z1;
  bool contains(double x, double y, double z, double m = 0) const {
    return x > x0 - m && x < x1 + m && y > y0 - m && y < y1 + m && z > z0 - m && z < z1 + m;
  }
};

const Box kBody{-0.35, 0.35, -0.3, 0.3, 0.0, 0.44};

PointCollision world(std::vector<Box> boxes, double margin) {
  return [boxes, margin](double x, double y, double z) {
    if (z < 0.02) return true;  // floor
    if (kBody.contains(x, y, z)) return true;
    for (const auto& b : boxes)
      if (b.contains(x, y, z, margin)) return true;
    return false;
  };
}

std::array<double, 3> ee(const hal::ArmModel& m, const hal::JointVector& q) {
  const auto t = m.forward_kinematics(q);
  return {t.x(), t.y(), t.z()};
}

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Independent check: dense points along every link against the true boxes.
bool arm_hits(const hal::ArmModel& m, const hal::JointVector& q, const Box& box) {
  const auto f = m.link_frames(q);
  for (int i = 1; i < hal::kArmJoints; ++i)
    for (int k = 0; k <= 100; ++k) {
      const double s = k / 100.0;
      const double x = f[i].x() + s * (f[i + 1].x() - f[i].x()), y = f[i].y() + s * (f[i + 1].y() - f[i].y()),
                   z = f[i].z() + s * (f[i + 1].z() - f[i].z());
      if (box.contains(x, y, z) || z < 0.0) return true;
    }
  return false;
}

}  // namespace

TEST(ArmPlanner, IkReachesReachablePoints) {
  const auto model = hal::ArmModel::default_manipulator();
  ArmPlanner p(model, ArmPlanConfig{});
  const auto col = world({}, 0);
  for (auto t : {std::array<double, 3>{0.6, 0.2, 0.8}, {0.5, -0.3, 1.0}, {0.7, 0.0, 0.6}, {0.3, 0.4, 1.2}}) {
    const auto q = p.inverse_kinematics(t[0], t[1], t[2], kReady, col);
    ASSERT_TRUE(q) << t[0] << "," << t[1] << "," << t[2];
    EXPECT_LT(dist(ee(model, *q), t), 0.01);
    EXPECT_TRUE(model.within_limits(*q));
    EXPECT_TRUE(p.state_valid(*q, col));
  }
}

TEST(ArmPlanner, IkWithApproachDirection) {
  const auto model = hal::ArmModel::default_manipulator();
  ArmPlanner p(model, ArmPlanConfig{});
  const auto q = p.inverse_kinematics(0.7, 0.0, 0.9, Vec3{1, 0, 0}, kReady, world({}, 0));
  ASSERT_TRUE(q);
  EXPECT_LT(dist(ee(model, *q), {0.7, 0.0, 0.9}), 0.01);
  const auto t = model.forward_kinematics(*q);
  EXPECT_GT(t(0, 2), 0.95);  // tool z axis along +x
}

TEST(ArmPlanner, IkRefusesUnreachable) {
  const auto model = hal::ArmModel::default_manipulator();
  ArmPlanner p(model, ArmPlanConfig{});
  EXPECT_FALSE(p.inverse_kinematics(2.0, 0.0, 0.8, kReady, world({}, 0)));
  EXPECT_FALSE(p.inverse_kinematics(0.6, 0.0, -0.2, kReady, world({}, 0)));  // under the floor
  // Reachable in free space, but inside an obstacle.
  const Box wall{0.55, 0.9, -1, 1, 0, 2};
  EXPECT_FALSE(p.inverse_kinematics(0.7, 0.0, 0.8, kReady, world({wall}, 0)));
}

TEST(ArmPlanner, PlanAvoidsBox) {
  const auto model = hal::ArmModel::default_manipulator();
  const Box box{0.25, 0.55, -0.55, -0.25, 0.7, 1.2};  // on the sweep from the front to the right side
  const auto plan_col = world({box}, 0.03);  // planning margin over the true box
  ArmPlanner p(model, ArmPlanConfig{});
  const hal::JointVector goal{M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  ASSERT_TRUE(p.state_valid(kReady, plan_col));
  ASSERT_TRUE(p.state_valid(goal, plan_col));
  ASSERT_FALSE(p.motion_valid(kReady, goal, plan_col));  // the direct sweep hits the box
  const auto path = p.plan(kReady, goal, plan_col);
  ASSERT_TRUE(path);
  ASSERT_GE(path->size(), 3u);
  EXPECT_EQ(path->front(), kReady);
  EXPECT_EQ(path->back(), goal);
  for (const auto& q : *path) {
    EXPECT_TRUE(model.within_limits(q));
    EXPECT_TRUE(p.state_valid(q, plan_col));
  }
  for (const auto& q : ArmPlanner::interpolate(*path, 0.005)) {
    ASSERT_TRUE(model.within_limits(q));
    ASSERT_FALSE(arm_hits(model, q, box));
  }
  std::printf("arm plan: %zu raw states, %zu waypoints\n", p.stats().last_raw_waypoints, p.stats().last_waypoints);
}

TEST(ArmPlanner, PlanDeterministicForSeed) {
  const auto model = hal::ArmModel::default_manipulator();
  const Box box{0.25, 0.55, -0.55, -0.25, 0.7, 1.2};  // on the sweep from the front to the right side
  const auto col = world({box}, 0.03);
  const hal::JointVector goal{M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  ArmPlanConfig cfg;
  cfg.seed = 7;
  cfg.timeout_s = 5.0;  // a solution, not the clock, ends the search
  const auto a = ArmPlanner(model, cfg).plan(kReady, goal, col);
  const auto b = ArmPlanner(model, cfg).plan(kReady, goal, col);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  for (size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i], (*b)[i]);
}

TEST(ArmPlanner, PlanDirectWhenFree) {
  const auto model = hal::ArmModel::default_manipulator();
  ArmPlanner p(model, ArmPlanConfig{});
  const hal::JointVector goal{M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  const auto path = p.plan(kReady, goal, world({}, 0));
  ASSERT_TRUE(path);
  EXPECT_EQ(path->size(), 2u);
  // An invalid goal is refused.
  hal::JointVector bad = goal;
  bad[1] = 4.0;  // beyond the limit
  EXPECT_FALSE(p.plan(kReady, bad, world({}, 0)));
}

TEST(ArmPlanner, StraightLineFollowsLine) {
  const auto model = hal::ArmModel::default_manipulator();
  ArmPlanner p(model, ArmPlanConfig{});
  const auto col = world({}, 0);
  const auto p0 = ee(model, kReady);
  for (auto d : {std::array<double, 3>{-0.2, 0.0, 0.0}, {0.0, 0.15, 0.1}, {0.1, 0.0, -0.2}}) {
    const auto path = p.straight_line(kReady, d[0], d[1], d[2], 10, col);
    ASSERT_TRUE(path);
    ASSERT_EQ(path->size(), 11u);
    for (size_t i = 0; i < path->size(); ++i) {
      const double s = double(i) / 10;
      EXPECT_LT(dist(ee(model, (*path)[i]), {p0[0] + s * d[0], p0[1] + s * d[1], p0[2] + s * d[2]}), 0.01);
    }
    // Between waypoints (joint-space interpolation) the tool stays near the line.
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (const auto& q : ArmPlanner::interpolate(*path, 0.01)) {
      const auto e = ee(model, q);
      const std::array<double, 3> r{e[0] - p0[0], e[1] - p0[1], e[2] - p0[2]};
      const double along = (r[0] * d[0] + r[1] * d[1] + r[2] * d[2]) / len;
      const double off2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - along * along;
      EXPECT_LT(std::sqrt(std::max(0.0, off2)), 0.015);
    }
  }
  // Into the floor: refused.
  EXPECT_FALSE(p.straight_line(kReady, 0.0, 0.0, -1.0, 10, col));
}
