#pragma once
// hal::Base over CANopen: two CiA 402 wheel drives (left, right) in profile
// velocity mode on a CanopenMaster. v/omega -> wheel speeds from the wheel
// radius and the track width (the gear ratio and encoder resolution are the
// drives'); odometry integrates the actual wheel velocities the drives report
// in their TPDOs. stop() is a CiA 402 quick stop; the next command re-enables.
//
//   master.poll(now); base.update(now);   // every cycle, after the master
#include <string>

#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_master.hpp"
#include "hal/actuators.hpp"
#include "hal/types.hpp"

namespace dvlc::drivers {

struct WheelSpeeds {
  double left = 0, right = 0;  // rad/s at the wheel, positive = forward
};

struct Twist {
  double v = 0, omega = 0;  // m/s, rad/s
};

struct Odometry {
  double x = 0, y = 0, yaw = 0;  // integrated in the odometry frame
  double v = 0, omega = 0;       // latest measured twist
  double distance = 0;           // path length travelled, m
  hal::Time stamp{0};
};

struct CanBaseStats {
  uint64_t commands = 0, clamped = 0, stops = 0, enables = 0, updates = 0;
};

// Differential-drive kinematics (pure).
WheelSpeeds base_inverse_kinematics(const canopen::BaseConfig& cfg, double v, double omega);
Twist base_forward_kinematics(const canopen::BaseConfig& cfg, const WheelSpeeds& w);

class CanBase final : public hal::Base {
 public:
  CanBase(canopen::CanopenMaster& master, const canopen::BaseConfig& cfg);

  // Configures both drives over SDO and enables them (asynchronously).
  void configure(hal::Time now, bool enable_when_configured = true);
  // Enables both drives (held ones, or after a quick stop).
  void enable(hal::Time now);
  // Odometry integration; call after every master.poll().
  void update(hal::Time now);

  void command(double v, double omega) override;
  void stop() override;
  hal::ActuatorState state() const override;
  double max_speed() const override { return cfg_.max_speed; }
  double max_yaw_rate() const override { return cfg_.max_yaw_rate; }
  std::string fault() const override;

  const Odometry& odometry() const { return odom_; }
  void reset_odometry(const hal::Pose& p = {});
  Twist commanded() const { return cmd_; }
  WheelSpeeds measured_wheels() const;
  canopen::Cia402Drive& left() { return left_; }
  canopen::Cia402Drive& right() { return right_; }
  const CanBaseStats& stats() const { return stats_; }
  std::string status() const;

 private:
  canopen::CanopenMaster& master_;
  canopen::BaseConfig cfg_;
  canopen::Cia402Drive& left_;
  canopen::Cia402Drive& right_;
  Twist cmd_;
  Odometry odom_;
  bool have_update_ = false;
  CanBaseStats stats_;
};

}  // namespace dvlc::drivers
