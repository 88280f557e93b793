// Differential-drive kinematics and odometry integration, and the YAML
// configuration of the CAN actuators.
#include <gtest/gtest.h>

#include <cmath>

#include "can_rig.hpp"
#include "drivers/canopen/can_config.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace dvlc::drivers::canopen;
using dvlc::test::CanRig;
using namespace std::chrono_literals;

TEST(BaseKinematics, InverseAndForward) {
  BaseConfig c = BaseConfig::defaults();  // r = 0.1, track 0.5
  auto w = base_inverse_kinematics(c, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(w.left, 10.0);
  EXPECT_DOUBLE_EQ(w.right, 10.0);
  w = base_inverse_kinematics(c, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(w.left, -5.0);  // (0 - 2 * 0.25) / 0.1
  EXPECT_DOUBLE_EQ(w.right, 5.0);
  const auto t = base_forward_kinematics(c, {4.0, 6.0});
  EXPECT_DOUBLE_EQ(t.v, 0.5);
  EXPECT_DOUBLE_EQ(t.omega, 0.4);  // 0.1 * 2 / 0.5
}

TEST(BaseKinematics, ClampsAndKeepsCurvature) {
  CanRig rig("kin_clamp");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.command(5.0, 0.0);  // above max_speed 1.0
  EXPECT_DOUBLE_EQ(base.commanded().v, 1.0);
  base.command(1.0, 2.0);  // wheels 5 and 15 rad/s: right wheel at its 15 rad/s limit
  EXPECT_NEAR(base.commanded().v / base.commanded().omega, 0.5, 1e-9);
  EXPECT_EQ(base.stats().clamped, 1u);
}

TEST(BaseOdometry, DrivesACircle) {
  CanRig rig("kin_circle");
  auto& base = rig.add_base();
  rig.run(500ms);
  base.reset_odometry({1.0, 2.0, 0.0, 0.0});
  base.command(0.5, 0.5);  // radius 1 m
  rig.run(300ms);          // ramp
  const double yaw0 = base.odometry().yaw;
  rig.run(std::chrono::milliseconds(static_cast<int>(M_PI / 0.5 * 1000)));  // half a turn at steady state
  EXPECT_NEAR(std::remainder(base.odometry().yaw - yaw0 - M_PI, 2 * M_PI), 0.0, 0.02);
  // Centre of the circle is 1 m to the left of the start heading.
  const double cx = 1.0, cy = 3.0;
  EXPECT_NEAR(std::hypot(base.odometry().x - cx, base.odometry().y - cy), 1.0, 0.02);
}

TEST(CanConfigYaml, ParsesTheCanSection) {
  CanConfig cfg;
  const auto st = parse_can_config(R"(
name: robot2
can:
  bus: udp:239.0.0.1:20000
  master: {node_id: 100, heartbeat_period_ms: 50, sdo_timeout_ms: 80}
  base:
    gear_ratio: 25
    counts_per_rev: 8192
    command_timeout_ms: 200
    left: {node: 3}
    right: {node: 4}
    wheel_radius: 0.08
    track_width: 0.42
    max_speed: 0.8
  arm:
    nodes: [21, 22, 23, 24, 25, 26]
    gear_ratio: 120
    limits: [[-1, 1], [-2, 2], [-2, 2], [-3, 3], [-3, 3], [-3, 3]]
)",
                                  cfg);
  ASSERT_TRUE(st) << st.message;
  EXPECT_EQ(cfg.bus_uri, "udp:239.0.0.1:20000");
  EXPECT_EQ(cfg.master.node_id, 100);
  EXPECT_EQ(cfg.master.heartbeat_period, 50ms);
  EXPECT_EQ(cfg.master.sdo_timeout, 80ms);
  ASSERT_TRUE(cfg.base);
  EXPECT_EQ(cfg.base->left.node, 3);
  EXPECT_EQ(cfg.base->right.node, 4);
  EXPECT_TRUE(cfg.base->right.inverted);
  EXPECT_DOUBLE_EQ(cfg.base->left.gear_ratio, 25);
  EXPECT_NEAR(cfg.base->right.counts_per_rad, 8192 / (2 * M_PI), 1e-9);
  EXPECT_EQ(cfg.base->left.command_timeout, 200ms);
  EXPECT_DOUBLE_EQ(cfg.base->wheel_radius, 0.08);
  ASSERT_TRUE(cfg.arm);
  EXPECT_EQ(cfg.arm->joints[5].node, 26);
  EXPECT_DOUBLE_EQ(cfg.arm->joints[0].gear_ratio, 120);
  EXPECT_DOUBLE_EQ(cfg.arm->model.joints[0].upper, 1.0);
  EXPECT_EQ(cfg.arm->joints[0].mode, cia402::Mode::ProfilePosition);
}

TEST(CanConfigYaml, ErrorsNameTheKey) {
  CanConfig cfg;
  auto st = parse_can_config("can:\n  base:\n    left: {node: 300}\n", cfg);
  EXPECT_FALSE(st);
  EXPECT_NE(st.message.find("can.base.left.node"), std::string::npos) << st.message;
  st = parse_can_config("can:\n  arm:\n    nodes: [1, 2]\n", cfg);
  EXPECT_NE(st.message.find("can.arm.nodes"), std::string::npos) << st.message;
  st = parse_can_config("can: [unclosed", cfg);
  EXPECT_FALSE(st);
  st = load_can_config("/nonexistent.yaml", cfg);
  EXPECT_NE(st.message.find("cannot read"), std::string::npos);
}
