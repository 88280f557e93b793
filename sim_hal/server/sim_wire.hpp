#pragma once
// The payloads of the simulator link (pure codecs, little-endian): what
// dvlc-world sends a robot (body state, LiDAR sweep, camera frame, the tick)
// and what the robot sends back (body commands, events, status, the ack).
// LiDAR points are quantised to millimetres (int16) and the sweep and every
// image are zlib-compressed (level 1: the world encodes several per tick).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hal/actuators.hpp"
#include "hal/types.hpp"

namespace dvlc::sim {

enum class SimKind : uint8_t {
  // world -> robot
  Body = 1,    // BodyState
  Lidar = 2,   // LidarFrame
  Camera = 3,  // CameraFrame
  Tick = 4,    // no payload; seq = tick number, time = sim time
  End = 5,     // the mission is over (payload: reason text)
  // robot -> world
  Hello = 20,   // JSON text {"type": "drone"|"mobile_manipulator", "pid": N}
  Ack = 21,     // seq = the tick handled (commands of that tick precede it)
  Flight = 22,  // FlightCommand
  Base = 23,    // BaseCommand
  Arm = 24,     // ArmCommand
  Event = 25,   // JSON text (an agent event the scorer needs)
  Status = 26,  // JSON text (steps, bytes_sent, vlm_calls, mode, done, ...)
  Bye = 27,     // the daemon stops (payload: reason text)
};
const char* to_string(SimKind k);

struct BodyState {
  hal::Pose pose;
  bool moving = false;
  bool has_arm = false;
  hal::JointVector joints{};
  bool arm_moving = false;
  bool gripper_closed = false;
};

struct LidarFrame {
  double max_range = 20.0;
  double mount_height = 0.0;
  hal::LidarScan scan;
};

struct CameraFrame {
  int index = 0;  // 0 front, 1 left, 2 back, 3 right
  hal::CameraInfo info;
  hal::Image image;
};

struct FlightCommand {
  double vx = 0, vy = 0, vz = 0, yaw_rate = 0;
  bool hover = false;
};
struct BaseCommand {
  double v = 0, omega = 0;
  bool stop = false;
};
struct ArmCommand {
  bool stop = false;
  bool has_target = false;
  hal::JointVector target{};
  bool gripper_closed = false;
};

std::vector<uint8_t> encode(const BodyState& b);
std::vector<uint8_t> encode(const LidarFrame& f);
std::vector<uint8_t> encode(const CameraFrame& f);
std::vector<uint8_t> encode(const FlightCommand& c);
std::vector<uint8_t> encode(const BaseCommand& c);
std::vector<uint8_t> encode(const ArmCommand& c);
std::vector<uint8_t> encode_text(const std::string& s);

// Nothing on a truncated or corrupt payload.
std::optional<BodyState> decode_body(const std::vector<uint8_t>& p);
std::optional<LidarFrame> decode_lidar(const std::vector<uint8_t>& p);
std::optional<CameraFrame> decode_camera(const std::vector<uint8_t>& p);
std::optional<FlightCommand> decode_flight(const std::vector<uint8_t>& p);
std::optional<BaseCommand> decode_base(const std::vector<uint8_t>& p);
std::optional<ArmCommand> decode_arm(const std::vector<uint8_t>& p);
std::string decode_text(const std::vector<uint8_t>& p);

}  // namespace dvlc::sim
