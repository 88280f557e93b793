#include <gtest/gtest.h>

#include "hal/arm_model.hpp"

using namespace dvlc::hal;

// At q = 0 a UR-type arm is stretched along -x of its base: the end effector
// sits at x = mount_x + a2 + a3, y = -(d4 + d6), z = mount_z + d1 - d5.
TEST(ArmModel, ZeroPoseMatchesHandComputedReach) {
  const auto m = ArmModel::default_manipulator();
  const auto t = m.forward_kinematics({0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(t.x(), 0.1 - 0.425 - 0.392, 1e-9);
  EXPECT_NEAR(t.y(), -(0.109 + 0.082), 1e-9);
  EXPECT_NEAR(t.z(), 0.45 + 0.089 - 0.095, 1e-9);
}

// Turning the first joint by +90 degrees rotates the whole arm about the base z.
TEST(ArmModel, BaseJointRotatesTheReach) {
  const auto m = ArmModel::default_manipulator();
  const auto t = m.forward_kinematics({M_PI / 2, 0, 0, 0, 0, 0});
  EXPECT_NEAR(t.x(), 0.1 + (0.109 + 0.082), 1e-9);
  EXPECT_NEAR(t.y(), -0.425 - 0.392, 1e-9);
  EXPECT_NEAR(t.z(), 0.45 + 0.089 - 0.095, 1e-9);
}

TEST(ArmModel, LimitsAreChecked) {
  const auto m = ArmModel::default_manipulator();
  EXPECT_TRUE(m.within_limits({0, 0, 0, 0, 0, 0}));
  EXPECT_FALSE(m.within_limits({0, 4.0, 0, 0, 0, 0}));
}
