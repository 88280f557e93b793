#pragma once
// A moving body of the simulated world (one per robot). Bodies live in
// kinematics/; the world steps them at its fixed dt and asks them for their
// end effector to operate doors.
#include <optional>

#include "hal/types.hpp"
#include "sim_hal/world/door_model.hpp"

namespace dvlc::sim {

class World;

enum class BodyType { Drone, MobileManipulator };
const char* to_string(BodyType t);

struct BodyStats {
  int collisions = 0;
  double distance_m = 0;
};

class Body {
 public:
  explicit Body(int robot_id) : robot_id_(robot_id) {}
  virtual ~Body() = default;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  int robot_id() const { return robot_id_; }
  virtual BodyType type() const = 0;
  // World pose; z is the body's height above the floor (a drone's altitude).
  virtual hal::Pose pose() const = 0;
  virtual void set_pose(const hal::Pose& p) = 0;
  virtual double radius() const = 0;
  // World-frame velocity of the body's centre.
  virtual Vec2 velocity() const = 0;
  // Advances by dt seconds against the world's obstacles.
  virtual void step(double dt, World& world) = 0;
  // World-frame end effector, for bodies with an arm.
  virtual std::optional<Vec3> end_effector() const { return std::nullopt; }
  // Whether the gripper at the end effector is closed (bodies with an arm).
  virtual bool gripper_closed() const { return false; }

  const BodyStats& stats() const { return stats_; }

 protected:
  BodyStats stats_;

 private:
  int robot_id_;
};

}  // namespace dvlc::sim
