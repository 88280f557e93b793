// CanArm over the simulated joint drives: profile position moves with the
// new-setpoint handshake, joint limit refusal before anything is sent,
// gripper output, quick stop.
#include <gtest/gtest.h>

#include <cmath>

#include "can_rig.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace dvlc::drivers::canopen;
using dvlc::test::CanRig;
using namespace std::chrono_literals;

TEST(CanArm, MovesToJointTargets) {
  CanRig rig("arm_move");
  auto& arm = rig.add_arm();
  rig.run_until([&] { return arm.state() == hal::ActuatorState::Ready; }, 2s);
  ASSERT_EQ(arm.state(), hal::ActuatorState::Ready) << arm.status();
  const hal::JointVector q{0.5, -0.3, 1.0, 0.0, -1.2, 0.25};
  ASSERT_TRUE(arm.command_joints(q));
  rig.run(50ms);
  EXPECT_EQ(arm.state(), hal::ActuatorState::Moving);
  const auto t = rig.run_until([&] { return arm.state() == hal::ActuatorState::Ready; }, 5s);
  EXPECT_LT(t, 3s) << arm.status();
  const auto got = arm.joints();
  for (int i = 0; i < hal::kArmJoints; ++i) {
    EXPECT_NEAR(got[i], q[i], 1e-3) << "joint " << i;
    EXPECT_NEAR(rig.sims.at(i).output_position(), q[i], 1e-3);
  }
  EXPECT_EQ(arm.joint(0).stats().setpoints_acknowledged, 1u);
  // A second target, relative to where it is now.
  hal::JointVector q2 = q;
  q2[0] = -0.5;
  ASSERT_TRUE(arm.command_joints(q2));
  rig.run_until([&] { return arm.state() == hal::ActuatorState::Ready; }, 5s);
  EXPECT_NEAR(arm.joints()[0], -0.5, 1e-3);
  EXPECT_EQ(arm.joint(0).stats().setpoints_acknowledged, 2u);
}

TEST(CanArm, SpeedIsLimitedByTheJointMaxVelocity) {
  CanRig rig("arm_speed");
  auto& arm = rig.add_arm();
  rig.run(500ms);
  ASSERT_TRUE(arm.command_joints({3.0, 0, 0, 0, 0, 0}));
  double peak = 0;
  for (int i = 0; i < 600; ++i) {
    rig.step(5ms);
    peak = std::max(peak, std::abs(rig.sims.at(0).output_velocity()));
  }
  EXPECT_LE(peak, arm.model().joints[0].max_velocity + 1e-4);
  EXPECT_GT(peak, 0.9 * arm.model().joints[0].max_velocity);
}

TEST(CanArm, RefusesTargetsOutsideLimits) {
  CanRig rig("arm_limits");
  auto& arm = rig.add_arm();
  rig.run(500ms);
  const auto rpdo_before = arm.joint(1).stats().rpdo_sent;
  EXPECT_FALSE(arm.command_joints({0, 4.0, 0, 0, 0, 0}));  // joint 2 limit is pi
  EXPECT_EQ(arm.last_refusal(), "joint 2 target 4.000 rad outside [-3.142, 3.142]");
  EXPECT_FALSE(arm.command_joints({0, 0, 0, 0, 0, NAN}));
  EXPECT_EQ(arm.stats().refused, 2u);
  rig.run(200ms);
  // Nothing moved and no setpoint was raised.
  for (int i = 0; i < hal::kArmJoints; ++i) EXPECT_EQ(rig.sims.at(i).output_position(), 0.0);
  EXPECT_EQ(arm.joint(1).stats().setpoints_acknowledged, 0u);
  EXPECT_GT(arm.joint(1).stats().rpdo_sent, rpdo_before);  // still refreshing the hold
}

TEST(CanArm, GripperAndQuickStop) {
  CanRig rig("arm_grip");
  auto& arm = rig.add_arm();
  rig.run(500ms);
  arm.set_gripper(true);
  rig.run(50ms);
  EXPECT_TRUE(arm.gripper_closed());
  EXPECT_EQ(rig.sims.at(5).digital_outputs(), kGripperOutputBit);
  arm.set_gripper(false);
  rig.run(50ms);
  EXPECT_EQ(rig.sims.at(5).digital_outputs(), 0u);
  ASSERT_TRUE(arm.command_joints({2.0, 0, 0, 0, 0, 0}));
  rig.run(500ms);
  arm.stop();
  rig.run(300ms);
  const double p = rig.sims.at(0).output_position();
  EXPECT_EQ(rig.sims.at(0).output_velocity(), 0.0);
  EXPECT_LT(p, 1.5);
  rig.run(300ms);
  EXPECT_EQ(rig.sims.at(0).output_position(), p);
  ASSERT_TRUE(arm.command_joints({1.0, 0, 0, 0, 0, 0}));  // resumes
  rig.run_until([&] { return arm.state() == hal::ActuatorState::Ready; }, 5s);
  EXPECT_NEAR(arm.joints()[0], 1.0, 1e-3);
}

TEST(CanArm, BaseAndArmShareOneBus) {
  CanRig rig("arm_and_base");
  auto& base = rig.add_base();
  auto& arm = rig.add_arm();
  rig.run(1s);
  EXPECT_TRUE(base.left().enabled());
  EXPECT_EQ(arm.state(), hal::ActuatorState::Ready) << rig.master.status();
  base.command(0.2, 0.1);
  ASSERT_TRUE(arm.command_joints({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  rig.run(2s);
  EXPECT_NEAR(arm.joints()[5], 0.6, 1e-3);
  EXPECT_NEAR(base.odometry().v, 0.2, 1e-3);
}
