#pragma once
// Configuration of a robot's CAN actuators, as in the `can:` section of its
// YAML: bus URI, master node id and timing, and per drive the node id, gear
// ratio, encoder resolution, limits and timeouts. Plain structs with the
// defaults of the mobile manipulator; load_can_config() reads the YAML.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "drivers/can/setup_status.hpp"
#include "drivers/canopen/cia402.hpp"
#include "hal/actuators.hpp"
#include "hal/arm_model.hpp"
#include "hal/clock.hpp"

namespace dvlc::drivers::canopen {

using namespace std::chrono_literals;

constexpr hal::Duration kHeartbeatPeriod = 100ms;       // master heartbeat producer
constexpr hal::Duration kSdoTimeout = 100ms;            // per SDO transfer
constexpr hal::Duration kDriveHeartbeatTimeout = 300ms; // drive quick-stops without the master's heartbeat
constexpr hal::Duration kCommandTimeout = 250ms;        // drive quick-stops without an RPDO
constexpr hal::Duration kCommandPeriod = 20ms;          // master refreshes every RPDO this often
constexpr hal::Duration kEnableTimeout = 1s;            // switch-on sequence must finish by then
constexpr hal::Duration kNodeHeartbeatTimeout = 350ms;  // master declares a drive lost
constexpr double kDefaultCountsPerRad = 4096.0 / (2.0 * M_PI);  // 12-bit encoder on the motor

struct DriveConfig {
  uint8_t node = 1;
  cia402::Mode mode = cia402::Mode::ProfileVelocity;
  double gear_ratio = 1.0;                      // motor radians per output radian
  double counts_per_rad = kDefaultCountsPerRad; // encoder counts per motor radian
  bool inverted = false;                        // positive output = negative motor direction
  double max_velocity = 10.0;                   // rad/s at the output
  double acceleration = 20.0;                   // rad/s^2 at the output
  double quick_stop_deceleration = 100.0;       // rad/s^2 at the output
  hal::Duration command_timeout = kCommandTimeout;
  hal::Duration heartbeat_timeout = kDriveHeartbeatTimeout;
  hal::Duration command_period = kCommandPeriod;
  hal::Duration enable_timeout = kEnableTimeout;

  double counts_per_output_rad() const { return gear_ratio * counts_per_rad * (inverted ? -1.0 : 1.0); }
};

struct MasterConfig {
  uint8_t node_id = 127;
  hal::Duration heartbeat_period = kHeartbeatPeriod;
  hal::Duration sdo_timeout = kSdoTimeout;
  hal::Duration node_heartbeat_timeout = kNodeHeartbeatTimeout;
  hal::Duration sync_period = hal::Duration::zero();  // 0 = no SYNC producer
  hal::Duration send_deadline = 2ms;
};

struct BaseConfig {
  DriveConfig left;
  DriveConfig right;
  double wheel_radius = 0.1;  // m
  double track_width = 0.5;   // m between the wheel contact points
  double max_speed = 1.0;     // m/s
  double max_yaw_rate = 2.0;  // rad/s
  static BaseConfig defaults();
};

struct ArmConfig {
  std::array<DriveConfig, hal::kArmJoints> joints;
  hal::ArmModel model = hal::ArmModel::default_manipulator();
  double position_tolerance = 0.01;  // rad: joint "at target"
  static ArmConfig defaults();
};

struct CanConfig {
  std::string bus_uri = "memory:can0";
  MasterConfig master;
  std::optional<BaseConfig> base;
  std::optional<ArmConfig> arm;
};

// Reads the `can:` mapping of a robot YAML (or a document that is only that
// mapping). Missing keys keep their defaults; errors name the key.
SetupStatus parse_can_config(const std::string& yaml_text, CanConfig& out);
SetupStatus load_can_config(const std::string& path, CanConfig& out);

}  // namespace dvlc::drivers::canopen
