#pragma once
// One door-opening job of a manipulator, for itself (execute) or for a
// teammate (assist): go to the approach point, face the door, locate the
// handle, reach it with the arm, pull, retract, check.
#include <optional>
#include <string>
#include <vector>

#include "hal/arm_model.hpp"
#include "hal/types.hpp"

namespace dvlc::onboard {

class GridMap;

// The normal of the wall a door sits in, pointing to `toward`; with
// `on_plane`, the door's position moved onto the wall's line (agent_assist.cpp).
hal::Vec2 door_normal(const GridMap& map, hal::Vec2 door, hal::Vec2 toward, hal::Vec2* on_plane = nullptr);

struct HandlePoint {
  double x = 0, y = 0, z = 0;  // world
};

struct Agent::AssistJob {
  enum class Stage { Navigate, Face, Locate, Reach, Pull, Retract, Check, Done };
  // A door to open, or an object to pick up (agent_pick.cpp: Navigate, Face,
  // Locate, Reach, then Pull closes the gripper and Retract lifts it stowed).
  enum class Kind { Door, Pick };
  Kind kind = Kind::Door;
  std::string object;  // Pick: what to pick, as the request named it ("red cup")
  double object_z = 0.8;
  int regrounds = 0;  // Pick: times it was seen out of reach and approached again
  int restands = 0;   // Door: times the base stood again in front of a handle the second look moved
  bool lidar_fix = false;  // Pick: the position came from LiDAR depth (not a ray through the map)
  uint32_t request_id = 0;
  int requester = -1;
  hal::Vec2 door;
  hal::Vec2 approach;
  hal::Vec2 normal;  // of the door's wall, towards our side
  // Door: the opening the check's LiDAR sweep saw (ends on the door's line).
  std::optional<std::pair<hal::Vec2, hal::Vec2>> doorway;
  Stage stage = Stage::Navigate;
  double started_s = 0;
  double stage_started_s = 0;
  int approach_attempts = 0;
  int open_attempts = 0;
  std::optional<HandlePoint> handle;
  std::vector<hal::JointVector> waypoints;
  size_t waypoint = 0;
  bool waiting_reply = false;
  bool refined = false;  // the handle was re-located with the camera facing it
  bool actuator_fault = false;  // given up on an actuator fault: nothing more is commanded
};

}  // namespace dvlc::onboard
