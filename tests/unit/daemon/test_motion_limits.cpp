// The motion limits of the robot YAML hold below every planner and decision:
// limits.max_speed and max_yaw_rate cap every command the MotionController
// sends to the base, on a planned route and when edging up to an object
// (creep), and no command leaves the geofence.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "hal/actuators.hpp"
#include "hal/robot_hal.hpp"
#include "onboard/agent/motion_controller.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/mapping/grid_map.hpp"

using namespace dvlc;

namespace {

class RecordingBase final : public hal::Base {
 public:
  void command(double v, double omega) override {
    last_v = v;
    last_omega = omega;
    max_v = std::max(max_v, std::abs(v));
    max_omega = std::max(max_omega, std::abs(omega));
    ++commands;
  }
  void stop() override { last_v = last_omega = 0; }
  hal::ActuatorState state() const override { return hal::ActuatorState::Ready; }
  double max_speed() const override { return 2.0; }  // the body could go faster than the YAML allows
  double max_yaw_rate() const override { return 3.0; }
  double last_v = 0, last_omega = 0, max_v = 0, max_omega = 0;
  int commands = 0;
};

std::string shipped_manipulator_yaml() {
  std::ifstream in("config/robots/manipulator2_sim.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

}  // namespace

TEST(MotionLimits, YamlSpeedYawRateAndGeofenceCapEveryBaseCommand) {
  std::string yaml = shipped_manipulator_yaml();
  replace(yaml, "geofence: [-0.5, -0.5, 24.5, 16.5]", "geofence: [0.0, 0.0, 6.0, 6.0]");
  replace(yaml, "  max_speed: 0.8\n  max_yaw_rate: 1.5\nagent:", "  max_speed: 0.3\n  max_yaw_rate: 0.5\nagent:");
  if (HasFatalFailure()) return;
  onboard::RobotConfigOptions opt;
  opt.require_environment = false;
  const auto r = onboard::parse_robot_config(yaml, "config/robots/manipulator2_sim.yaml", opt);
  ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors[0]);
  const onboard::AgentConfig ac = onboard::to_agent_config(r.config, r.team);

  RecordingBase base;
  hal::RobotHal hal;
  hal.base = &base;
  hal.body_radius = 0.35;
  onboard::MotionController mc(ac, hal);
  onboard::GridMap map(ac.grid);
  std::fill(map.cells().begin(), map.cells().end(), onboard::Cell::Free);

  // A route across the fenced area, driven by integrating the commands.
  hal::Pose pose{1.0, 1.0, 0.0, 0.0};
  ASSERT_TRUE(mc.go_to(map, pose, {5.0, 5.0}, 0.3));
  const double dt = 0.05;
  double t = 0;
  bool arrived = false;
  for (int i = 0; i < 4000 && !arrived; ++i, t += dt) {
    arrived = mc.update(map, pose, t) == onboard::MotionStatus::Arrived;
    pose.yaw += base.last_omega * dt;
    pose.x += base.last_v * std::cos(pose.yaw) * dt;
    pose.y += base.last_v * std::sin(pose.yaw) * dt;
    EXPECT_TRUE(ac.geofence.contains({pose.x, pose.y})) << "left the geofence at (" << pose.x << ", " << pose.y << ")";
  }
  EXPECT_TRUE(arrived) << "at (" << pose.x << ", " << pose.y << ")";
  EXPECT_GT(base.commands, 50);
  EXPECT_LE(base.max_v, 0.3 + 1e-9);
  EXPECT_GT(base.max_v, 0.25) << "the route was driven near the limit";
  EXPECT_LE(base.max_omega, 0.5 + 1e-9);

  // Edging closer asks for 1 m/s: the limit holds; at the fence it is refused.
  mc.creep({3.0, 3.0, 0.0, 0.0}, 1.0);
  EXPECT_NEAR(base.last_v, 0.3, 1e-9);
  mc.creep({5.95, 3.0, 0.0, 0.0}, 1.0);  // facing out of the fence, 5 cm from it
  EXPECT_EQ(base.last_v, 0.0);
}
