#pragma once
// A holonomic flying body: world-frame velocity commands, accelerations and
// speeds limited, altitude held within [min_altitude, max_altitude]. Its
// footprint is a cylinder from `altitude - clearance_below` to `altitude +
// height_above`: it passes over objects whose top is lower than that, and
// never through a wall or a door leaf (closed doors stand 2.1 m, above the
// highest altitude).
#include "sim_hal/world/body.hpp"

namespace dvlc::sim {

struct DroneParams {
  double max_speed = 2.0;      // m/s, horizontal
  double max_accel = 2.0;      // m/s^2, horizontal
  double max_climb_rate = 0.5; // m/s
  double max_yaw_rate = 1.5;   // rad/s
  double min_altitude = 1.2;
  double max_altitude = 2.0;
  double start_altitude = 1.5;
  double radius = 0.3;
  double clearance_below = 0.2;
  double height_above = 0.1;
};

class DroneBody final : public Body {
 public:
  DroneBody(int robot_id, const hal::Pose& start, DroneParams params = {});

  BodyType type() const override { return BodyType::Drone; }
  hal::Pose pose() const override { return pose_; }
  void set_pose(const hal::Pose& p) override;
  double radius() const override { return params_.radius; }
  Vec2 velocity() const override { return vel_; }
  void step(double dt, World& world) override;

  // World-frame velocity, climb rate and yaw rate; clamped to the limits.
  void command(double vx, double vy, double vz, double yaw_rate);
  void hover() { command(0, 0, 0, 0); }
  const DroneParams& params() const { return params_; }
  bool blocked() const { return blocked_; }

 private:
  DroneParams params_;
  hal::Pose pose_;
  Vec2 vel_;
  Vec2 cmd_vel_;
  double cmd_vz_ = 0, cmd_yaw_rate_ = 0;
  bool blocked_ = false;
};

}  // namespace dvlc::sim
